/* The axle files and road profiles of the model options (see load.h),
 * read with the library's table reader (vbi/io.h). */
#include "load.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "opt.h"
#include "vbi/io.h"

static int say(char *err, size_t size, int rc, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static int say(char *err, size_t size, int rc, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  cli_vsnprintf(err, size, fmt, ap);
  va_end(ap);
  return rc;
}

/* A failure of the table reader: "OPT FILE:LINE: reason". */
static int io_fail(const char *opt, const char *path, int st, const vbi_io_error *e, char *err, size_t size) {
  int rc = st == VBI_ENOMEM ? CLI_FAIL : CLI_USAGE;
  if (e->line) return say(err, size, rc, "%s %s:%zu: %s", opt, path, e->line, e->msg);
  return say(err, size, rc, "%s %s: %s", opt, path, e->msg);
}

/* A refused cell of column name, as "OPT FILE:LINE: name: 'x' is not a
 * number" (the reader's "column 'name': " prefix folded). */
static int cell_fail(const char *opt, const char *path, const char *name, int st, const vbi_io_error *e, char *err,
                     size_t size) {
  const char *rest = strstr(e->msg, "': ");
  if (strncmp(e->msg, "column '", 8) || !rest) return io_fail(opt, path, st, e, err, size);
  return say(err, size, CLI_USAGE, "%s %s:%zu: %s: %s", opt, path, e->line, name, rest + 3);
}

/* The columns a file may have: each named once, none unknown, the
 * required ones present.  col[i] gets the table column of names[i]
 * (t->ncol when absent). */
static int columns(const char *opt, const char *path, const vbi_table *t, const char *const *names, size_t nn,
                   size_t nreq, size_t *col, char *err, size_t size) {
  char list[200] = "";
  for (size_t i = 0, k = 0; i < nn && k < sizeof list; i++)
    k += (size_t)cli_snprintf(list + k, sizeof list - k, "%s%s", i ? ", " : "", names[i]);
  if (!t->header)
    return say(err, size, CLI_USAGE, "%s %s:%zu: the first line must name the columns (%s)", opt, path,
               t->nrow ? t->line[0] : 1, list);
  for (size_t i = 0; i < nn; i++) col[i] = t->ncol;
  for (size_t c = 0; c < t->ncol; c++) {
    size_t i = 0;
    while (i < nn && strcmp(t->names[c], names[i])) i++;
    if (i == nn)
      return say(err, size, CLI_USAGE, "%s %s:%zu: unknown column '%.40s' (the columns are %s)", opt, path,
                 t->header_line, t->names[c], list);
    col[i] = c;
  }
  char req[200] = "";
  for (size_t i = 0, k = 0; i < nreq && k < sizeof req; i++)
    k += (size_t)cli_snprintf(req + k, sizeof req - k, "%s%s", i ? ", " : "", names[i]);
  for (size_t i = 0; i < nreq; i++)
    if (col[i] == t->ncol)
      return say(err, size, CLI_USAGE, "%s %s:%zu: no column '%s' (required: %s)", opt, path, t->header_line,
                 names[i], req);
  return CLI_OK;
}

void cli_axles_write(FILE *f, const vbi_axle *v, size_t n) {
  int sprung = 0;
  for (size_t j = 0; j < n; j++) sprung |= v[j].mv > 0;
  fputs(sprung ? "offset_m,load_N,mv_kg,fv_hz,kv_N_m,xi_v,cv_N_s_m\n" : "offset_m,load_N\n", f);
  for (size_t j = 0; j < n; j++) {
    const vbi_axle *x = &v[j];
    cli_fprintf(f, "%.17g,%.17g", x->offset, x->load);
    if (!sprung) {
      fputc('\n', f);
      continue;
    }
    if (!(x->mv > 0)) {
      fputs(",,,,,\n", f);
      continue;
    }
    cli_fprintf(f, ",%.17g,", x->mv);
    if (x->fv != 0) cli_fprintf(f, "%.17g", x->fv);
    fputc(',', f);
    if (x->kv != 0) cli_fprintf(f, "%.17g", x->kv);
    fputc(',', f);
    if (x->xi_v != 0 || x->cv == 0) cli_fprintf(f, "%.17g", x->xi_v);
    fputc(',', f);
    if (x->cv != 0) cli_fprintf(f, "%.17g", x->cv);
    fputc('\n', f);
  }
}

int cli_loaded(const char *cmd, int rc, const char *msg) {
  if (rc == CLI_FAIL) return cli_fail(cmd, "%s", msg);
  if (rc) return cli_error(cmd, "%s", msg);
  return CLI_OK;
}

/* ---- axle sets ---- */

/* The columns of an axle file and the vbi_axle fields they fill (the
 * library's messages name the fields). */
static const struct {
  const char *name, *field;
  size_t off;
} axle_col[] = {
    {"offset_m", "offset", offsetof(vbi_axle, offset)}, {"load_N", "load", offsetof(vbi_axle, load)},
    {"mv_kg", "mv", offsetof(vbi_axle, mv)},            {"fv_hz", "fv", offsetof(vbi_axle, fv)},
    {"kv_N_m", "kv", offsetof(vbi_axle, kv)},           {"xi_v", "xi_v", offsetof(vbi_axle, xi_v)},
    {"cv_N_s_m", "cv", offsetof(vbi_axle, cv)},
};
enum { AXLE_COLS = sizeof axle_col / sizeof axle_col[0], AXLE_REQUIRED = 2 };

int cli_axles_train(cli_axles *a, const char *spec, char *err, size_t size) {
  int k;
  a->opt = "--train";
  if (!vbi_train_hslm_parse(spec, &k) || !strcmp(spec, "unit")) {
    size_t n = 1;
    a->v = calloc(VBI_TRAIN_HSLM_AXLES_MAX, sizeof *a->v);
    if (!a->v) return say(err, size, CLI_FAIL, "--train %s: out of memory", spec);
    if (!strcmp(spec, "unit")) a->v[0] = (vbi_axle){0, 1.0, 0, 0, 0, 0, 0};
    else vbi_train_hslm(k, a->v, VBI_TRAIN_HSLM_AXLES_MAX, &n);
    a->n = n;
    a->vehicles = 0;
    a->train = spec;
    return CLI_OK;
  }
  FILE *probe = fopen(spec, "r");
  if (!probe) return say(err, size, CLI_USAGE, "--train %s: not a built-in train (A1..A10, unit) nor a readable file", spec);
  fclose(probe);
  a->path = spec; /* a file: read as --axles reads it */
  return cli_axles_load(a, err, size);
}

int cli_axles_distribute(cli_axles *a, char *err, size_t size) {
  const char *O = a->opt ? a->opt : "--axles";
  if (a->spread) return CLI_OK;
  if (!a->v) return say(err, size, CLI_USAGE, "--distributed: only with --train or --axles (it spreads their loads)");
  if (a->vehicles)
    return say(err, size, CLI_USAGE, "--distributed: %s has sprung axles (the spread is for moving forces)", O);
  if (3 * a->n > VBI_AXLES_MAX)
    return say(err, size, CLI_USAGE, "--distributed: %zu axles spread to %zu points, at most %d", a->n, 3 * a->n,
               VBI_AXLES_MAX);
  vbi_axle *out = calloc(3 * a->n, sizeof *out);
  if (!out) return say(err, size, CLI_FAIL, "--distributed: out of memory");
  size_t n = 0;
  if (vbi_train_spread(a->v, a->n, VBI_TRAIN_SLEEPER_A, out, 3 * a->n, &n)) {
    free(out);
    return say(err, size, CLI_USAGE, "--distributed: %s: loads that cannot be spread", O);
  }
  free(a->v);
  free(a->line); /* the points are no longer the file's rows */
  a->line = NULL;
  a->v = out;
  a->n = n;
  a->spread = 1;
  return CLI_OK;
}

void cli_axles_spread_meta(FILE *f, const cli_axles *a) {
  if (a->spread)
    cli_fprintf(f, "# distributed: every load 25/50/25 %% at -%g, 0, +%g m (offsets shifted by %g m)\n",
            VBI_TRAIN_SLEEPER_A, VBI_TRAIN_SLEEPER_A, VBI_TRAIN_SLEEPER_A);
}

void cli_axles_free(cli_axles *a) {
  free(a->v);
  free(a->line);
  a->v = NULL;
  a->line = NULL;
  a->n = a->vehicles = 0;
  a->spread = 0;
}

int cli_axles_load(cli_axles *a, char *err, size_t size) {
  if (!a->path || a->v) return CLI_OK;
  const char *P = a->path, *O = a->opt ? a->opt : "--axles";
  vbi_table t;
  vbi_io_error e;
  int st = vbi_io_table_read(P, &t, &e);
  if (st) return io_fail(O, P, st, &e, err, size);
  const char *names[AXLE_COLS];
  for (size_t i = 0; i < AXLE_COLS; i++) names[i] = axle_col[i].name;
  size_t col[AXLE_COLS];
  int rc = columns(O, P, &t, names, AXLE_COLS, AXLE_REQUIRED, col, err, size);
  if (!rc && t.nrow == 0) rc = say(err, size, CLI_USAGE, "%s %s: no axles (one row per axle after the header)", O, P);
  if (!rc && t.nrow > VBI_AXLES_MAX)
    rc = say(err, size, CLI_USAGE, "%s %s: %zu axles, at most %d", O, P, t.nrow, VBI_AXLES_MAX);
  for (size_t i = 0; !rc && i < AXLE_COLS; i++) {
    size_t c;
    if (col[i] == t.ncol) continue;
    st = i < AXLE_REQUIRED ? vbi_io_table_column(&t, names[i], &c, &e)
                           : vbi_io_table_column_optional(&t, names[i], &c, &e);
    if (st) rc = cell_fail(O, P, names[i], st, &e, err, size);
  }
  if (!rc) {
    a->v = calloc(t.nrow, sizeof *a->v);
    a->line = malloc(t.nrow * sizeof *a->line);
    if (!a->v || !a->line) rc = say(err, size, CLI_FAIL, "%s %s: out of memory (%zu axles)", O, P, t.nrow);
  }
  for (size_t j = 0; !rc && j < t.nrow; j++) {
    vbi_axle *x = &a->v[j];
    for (size_t i = 0; i < AXLE_COLS; i++) {
      double v = col[i] == t.ncol ? 0 : t.data[j * t.ncol + col[i]];
      if (isnan(v)) v = 0; /* an empty optional cell */
      memcpy((char *)x + axle_col[i].off, &v, sizeof v);
    }
    a->line[j] = t.line[j];
    if (x->mv == 0) {
      /* a moving force: vehicle data would be silently unused */
      for (size_t i = 3; i < AXLE_COLS && !rc; i++) {
        double v;
        memcpy(&v, (const char *)x + axle_col[i].off, sizeof v);
        if (v != 0)
          rc = say(err, size, CLI_USAGE, "%s %s:%zu: %s: given for a moving force (mv_kg empty or 0)", O, P,
                   t.line[j], names[i]);
      }
    }
    a->vehicles += x->mv > 0;
  }
  if (!rc) a->n = t.nrow;
  else cli_axles_free(a);
  vbi_io_table_free(&t);
  return rc;
}

int cli_axles_why(const cli_axles *a, const char *msg, char *out, size_t size) {
  const char *colon = strstr(msg, ": ");
  if (!a->v || !a->line || !colon || strncmp(msg, "axles[", 6)) return 0;
  char *end;
  errno = 0;
  unsigned long j = strtoul(msg + 6, &end, 10);
  if (errno || *end != ']' || j >= a->n) return 0;
  char fields[300] = "";
  size_t k = 0;
  const char *p = msg, *pending = "";
  while (p < colon) {
    char pre[48];
    int n = cli_snprintf(pre, sizeof pre, "axles[%lu].", j);
    if (strncmp(p, pre, (size_t)n)) return 0; /* another axle, or not a field list */
    p += n;
    const char *e = colon, *an = strstr(p, " and "), *cm = strstr(p, ", ");
    if (an && an < e) e = an;
    if (cm && cm < e) e = cm;
    const char *name = NULL;
    for (size_t i = 0; i < AXLE_COLS && !name; i++)
      if (strlen(axle_col[i].field) == (size_t)(e - p) && !strncmp(axle_col[i].field, p, (size_t)(e - p)))
        name = axle_col[i].name;
    if (!name) return 0;
    if (k < sizeof fields) k += (size_t)cli_snprintf(fields + k, sizeof fields - k, "%s%s", pending, name);
    pending = e == an ? " and " : ", ";
    p = e == colon ? colon : e + strlen(pending);
  }
  cli_snprintf(out, size, "%s %s:%zu: %s%s", a->opt ? a->opt : "--axles", a->path, a->line[j], fields, colon);
  return 1;
}

/* ---- road profiles ---- */

void cli_road_free(cli_road *r) {
  vbi_profile_free(r->p);
  r->p = NULL;
  r->file = NULL;
}

/* The comma-separated items of s, at most cap, each NUL-terminated in
 * buf[i] (cap of 160 bytes): their count, or -1 when one is empty or too
 * long, or there are more than cap. */
#define ITEM 160
static int items(const char *s, char (*buf)[ITEM], int cap) {
  int n = 0;
  for (const char *p = s;; n++) {
    size_t len = strcspn(p, ",");
    if (n >= cap || len == 0 || len >= ITEM) return -1;
    memcpy(buf[n], p, len);
    buf[n][len] = '\0';
    if (!p[len]) return n + 1;
    p += len + 1;
  }
}

/* n numbers "a,b[,c]" of a ramp or a step. */
static int numbers(const char *what, const char *s, int n, double *v, char *err, size_t size) {
  char b[3][ITEM];
  if (items(s, b, n) != n) return say(err, size, CLI_USAGE, "--profile: %s needs %d numbers (got '%s')", what, n, s);
  for (int i = 0; i < n; i++)
    if (vbi_parse_double(b[i], &v[i])) return say(err, size, CLI_USAGE, "--profile: %s: '%s' is not a number", what, b[i]);
  return CLI_OK;
}

static int lib_fail(int st, const char *why, char *err, size_t size) {
  if (st == VBI_ENOMEM) return say(err, size, CLI_FAIL, "--profile: out of memory");
  return say(err, size, CLI_USAGE, "--profile: %s", why);
}

/* iso:C[,seed=N][,nmin=A][,nmax=B][,harmonics=K] */
static int load_iso(cli_road *r, const char *s, char *err, size_t size) {
  char b[5][ITEM];
  int n = items(s, b, 5);
  if (n < 0)
    return say(err, size, CLI_USAGE, "--profile: 'iso:%s' is not iso:C[,seed=N][,nmin=A][,nmax=B][,harmonics=K]", s);
  if (strlen(b[0]) != 1) return say(err, size, CLI_USAGE, "--profile: iso: '%s' is not an ISO 8608 class A..H", b[0]);
  char cls = b[0][0];
  unsigned long seed = CLI_ISO_SEED;
  double nmin = CLI_ISO_NMIN, nmax = CLI_ISO_NMAX;
  int K = CLI_ISO_HARMONICS, given[4] = {0, 0, 0, 0};
  static const char *const keys[4] = {"seed", "nmin", "nmax", "harmonics"};
  for (int i = 1; i < n; i++) {
    char *eq = strchr(b[i], '=');
    if (!eq) return say(err, size, CLI_USAGE, "--profile: iso: '%s' is not key=value (seed, nmin, nmax, harmonics)", b[i]);
    *eq = '\0';
    const char *v = eq + 1;
    int k = 0;
    while (k < 4 && strcmp(b[i], keys[k])) k++;
    if (k == 4) return say(err, size, CLI_USAGE, "--profile: iso: unknown key '%s' (seed, nmin, nmax, harmonics)", b[i]);
    if (given[k]++) return say(err, size, CLI_USAGE, "--profile: iso: %s given twice", b[i]);
    if (k == 0) {
      char *end;
      errno = 0;
      unsigned long x = strtoul(v, &end, 10);
      if (!(*v >= '0' && *v <= '9') || *end || errno) /* its range is vbi_profile_iso's to check */
        return say(err, size, CLI_USAGE, "--profile: seed: '%s' is not an integer in 1..%lu", v, CLI_ISO_SEED_MAX);
      seed = x;
    } else if (k == 3) {
      if (vbi_parse_int(v, &K)) return say(err, size, CLI_USAGE, "--profile: harmonics: '%s' is not an integer", v);
    } else {
      double x;
      if (vbi_parse_double(v, &x)) return say(err, size, CLI_USAGE, "--profile: %s: '%s' is not a number", b[i], v);
      *(k == 1 ? &nmin : &nmax) = x;
    }
  }
  char why[300];
  int st = vbi_profile_iso(cls, seed, nmin, nmax, K, &r->p, why, sizeof why);
  return st ? lib_fail(st, why, err, size) : CLI_OK;
}

/* harmonics:FILE, CSV n_cyc_m,amplitude_m,phase_rad */
static int load_harmonics(cli_road *r, char *err, size_t size) {
  static const char *const names[3] = {"n_cyc_m", "amplitude_m", "phase_rad"};
  const char *P = r->file, *O = "--profile";
  vbi_table t;
  vbi_io_error e;
  int st = vbi_io_table_read(P, &t, &e);
  if (st) return io_fail(O, P, st, &e, err, size);
  size_t col[3];
  int rc = columns(O, P, &t, names, 3, 3, col, err, size);
  if (!rc && (t.nrow < 1 || t.nrow > VBI_PROFILE_MAX_HARMONICS))
    rc = say(err, size, CLI_USAGE, "%s %s: %zu harmonics (1..%d needed)", O, P, t.nrow, VBI_PROFILE_MAX_HARMONICS);
  for (size_t i = 0; !rc && i < 3; i++) {
    size_t c;
    if ((st = vbi_io_table_column(&t, names[i], &c, &e))) rc = cell_fail(O, P, names[i], st, &e, err, size);
  }
  double *v = rc ? NULL : malloc(3 * t.nrow * sizeof *v);
  if (!rc && !v) rc = say(err, size, CLI_FAIL, "%s %s: out of memory", O, P);
  for (size_t k = 0; !rc && k < t.nrow; k++) {
    for (size_t i = 0; i < 3; i++) v[i * t.nrow + k] = t.data[k * t.ncol + col[i]];
    if (!(v[k] > 0))
      rc = say(err, size, CLI_USAGE, "%s %s:%zu: n_cyc_m: must be > 0 (got %g)", O, P, t.line[k], v[k]);
  }
  if (!rc) {
    char why[300];
    st = vbi_profile_harmonics(v, v + t.nrow, v + 2 * t.nrow, t.nrow, &r->p, why, sizeof why);
    if (st) rc = lib_fail(st, why, err, size);
  }
  free(v);
  vbi_io_table_free(&t);
  return rc;
}

/* samples:FILE, CSV x_m,r_m on a uniform grid */
static int load_samples(cli_road *r, char *err, size_t size) {
  static const char *const names[2] = {"x_m", "r_m"};
  const char *P = r->file, *O = "--profile";
  vbi_table t;
  vbi_io_error e;
  int st = vbi_io_table_read(P, &t, &e);
  if (st) return io_fail(O, P, st, &e, err, size);
  size_t col[2], N = t.nrow, C = t.ncol;
  int rc = columns(O, P, &t, names, 2, 2, col, err, size);
  if (!rc && N < 4) rc = say(err, size, CLI_USAGE, "%s %s: %zu samples, at least 4 needed", O, P, N);
  if (!rc && N > VBI_PROFILE_MAX_SAMPLES)
    rc = say(err, size, CLI_USAGE, "%s %s: %zu samples, at most %d", O, P, N, VBI_PROFILE_MAX_SAMPLES);
  for (size_t i = 0; !rc && i < 2; i++) {
    size_t c;
    if ((st = vbi_io_table_column(&t, names[i], &c, &e))) rc = cell_fail(O, P, names[i], st, &e, err, size);
  }
  double x0 = rc ? 0 : t.data[col[0]], dx = rc ? 0 : (t.data[(N - 1) * C + col[0]] - x0) / (double)(N - 1);
  for (size_t k = 1; !rc && k < N; k++) {
    double step = t.data[k * C + col[0]] - t.data[(k - 1) * C + col[0]];
    if (!(step > 0))
      rc = say(err, size, CLI_USAGE, "%s %s:%zu: x_m: does not increase (step %.9g m)", O, P, t.line[k], step);
    else if (!(fabs(step - dx) <= VBI_IO_STEP_TOL * dx))
      rc = say(err, size, CLI_USAGE, "%s %s:%zu: x_m: not uniform (step %.9g m, mean step %.9g m)", O, P, t.line[k],
               step, dx);
  }
  double *v = rc ? NULL : malloc(N * sizeof *v);
  if (!rc && !v) rc = say(err, size, CLI_FAIL, "%s %s: out of memory", O, P);
  for (size_t k = 0; !rc && k < N; k++) v[k] = t.data[k * C + col[1]];
  if (!rc) {
    char why[300];
    st = vbi_profile_samples(x0, dx, v, N, &r->p, why, sizeof why);
    if (st) rc = lib_fail(st, why, err, size);
  }
  free(v);
  vbi_io_table_free(&t);
  return rc;
}

int cli_road_load(cli_road *r, char *err, size_t size) {
  if (!r->spec || r->p) return CLI_OK;
  const char *s = r->spec, *colon = strchr(s, ':');
  char name[16];
  vbi_profile_kind kind;
  size_t len = colon ? (size_t)(colon - s) : 0;
  if (!colon || len >= sizeof name || (memcpy(name, s, len), name[len] = '\0', vbi_profile_kind_parse(name, &kind)))
    return say(err, size, CLI_USAGE, "--profile: '%s' is not one of " CLI_PROFILE_SPECS, s);
  const char *rest = colon + 1;
  int rc;
  char why[300];
  double v[3];
  switch (kind) {
  case VBI_PROFILE_ISO: rc = load_iso(r, rest, err, size); break;
  case VBI_PROFILE_HARMONICS:
  case VBI_PROFILE_SAMPLES:
    if (!*rest) return say(err, size, CLI_USAGE, "--profile: %s: the file is missing (%s:FILE)", name, name);
    r->file = rest;
    rc = kind == VBI_PROFILE_HARMONICS ? load_harmonics(r, err, size) : load_samples(r, err, size);
    break;
  case VBI_PROFILE_RAMP:
    if ((rc = numbers("ramp:H,X1,X2", rest, 3, v, err, size))) break;
    rc = vbi_profile_ramp(v[0], v[1], v[2], &r->p, why, sizeof why);
    if (rc) rc = lib_fail(rc, why, err, size);
    break;
  default:
    if ((rc = numbers("step:H,X", rest, 2, v, err, size))) break;
    rc = vbi_profile_step(v[0], v[1], &r->p, why, sizeof why);
    if (rc) rc = lib_fail(rc, why, err, size);
    break;
  }
  if (rc) cli_road_free(r);
  return rc;
}

int cli_road_covers(const cli_road *r, double lo, double hi, char *err, size_t size) {
  double a, b;
  if (!r->p || vbi_profile_span(r->p, &a, &b) || (a <= lo && b >= hi)) return CLI_OK;
  return say(err, size, CLI_USAGE,
             "--profile %s: the samples cover x in [%.9g, %.9g) m, not all of [%.9g, %.9g] m (approach and bridge)",
             r->file ? r->file : r->spec, a, b, lo, hi);
}

void cli_road_meta(FILE *f, const cli_road *r) {
  vbi_profile_info in;
  if (!r->p || vbi_profile_get_info(r->p, &in)) return;
  char spec[1200];
  cli_escape(r->spec, spec, sizeof spec);
  const vbi_enum *e = vbi_profile_kind_enum();
  cli_fprintf(f, "# profile: %s\n# profile_kind: %s (%s)\n", spec, vbi_profile_kind_name(in.kind), e->items[in.kind].help);
  switch (in.kind) {
  case VBI_PROFILE_ISO:
    cli_fprintf(f, "# profile_class: %c\n# profile_gd_n0_m3: %.17g\n# profile_n0_cyc_m: %.17g\n# profile_seed: %lu\n",
            in.cls, vbi_profile_iso_gd(in.cls), VBI_PROFILE_ISO_N0, in.seed);
    cli_fprintf(f, "# profile_nmin_cyc_m: %.17g\n# profile_nmax_cyc_m: %.17g\n# profile_harmonics: %zu\n", in.nmin,
            in.nmax, in.harmonics);
    break;
  case VBI_PROFILE_HARMONICS: cli_fprintf(f, "# profile_harmonics: %zu\n", in.harmonics); break;
  case VBI_PROFILE_SAMPLES:
    cli_fprintf(f, "# profile_samples: %zu\n# profile_x0_m: %.17g\n# profile_dx_m: %.17g\n# profile_harmonics: %zu\n",
            in.samples, in.x0, in.dx, in.harmonics);
    break;
  case VBI_PROFILE_RAMP:
    cli_fprintf(f, "# profile_h_m: %.17g\n# profile_x1_m: %.17g\n# profile_x2_m: %.17g\n", in.h, in.x1, in.x2);
    break;
  default: cli_fprintf(f, "# profile_h_m: %.17g\n# profile_x_m: %.17g\n", in.h, in.x1); break;
  }
}
