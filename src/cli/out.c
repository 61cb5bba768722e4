/* Atomic output files and their cleanup on signals (see out.h). */
#include "out.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd.h"

/* Temporary files to remove if the process dies: fixed storage, because
 * the signal handler may only call async-signal-safe functions. */
#define SLOTS 32
static char slot_path[SLOTS][PATH_MAX];
static volatile sig_atomic_t slot_used[SLOTS];
static volatile sig_atomic_t handlers_installed;

static void remove_all(void) {
  for (int i = 0; i < SLOTS; i++)
    if (slot_used[i]) unlink(slot_path[i]);
}

static void on_signal(int sig) {
  remove_all();
  signal(sig, SIG_DFL);
  raise(sig);
}

static void install(void) {
  if (handlers_installed) return;
  handlers_installed = 1;
  atexit(remove_all);
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    struct sigaction old;
    /* keep an ignored signal ignored (vbi plot ignores SIGPIPE itself) */
    if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sigs[i], &sa, NULL);
  }
}

static int slot_take(const char *path) {
  if (strlen(path) >= PATH_MAX) return -1;
  install();
  for (int i = 0; i < SLOTS; i++)
    if (!slot_used[i]) {
      strcpy(slot_path[i], path);
      slot_used[i] = 1;
      return i;
    }
  return -1;
}

static void slot_free(int i) {
  if (i >= 0) slot_used[i] = 0;
}

/* mkstemp makes 0600 files; outputs get the mode of the file they replace,
 * or the usual 0666 & ~umask. */
static void permissions(int fd, const char *target) {
  struct stat st;
  if (target && stat(target, &st) == 0 && S_ISREG(st.st_mode)) {
    fchmod(fd, st.st_mode & 07777);
    return;
  }
  mode_t u = umask(0);
  umask(u);
  fchmod(fd, 0666 & ~u);
}

static int open_direct(const char *cmd, const char *path, cli_out *o) {
  o->f = fopen(path, "w");
  if (!o->f) return cli_fail(cmd, "-o %s: cannot write: %s", path, strerror(errno));
  o->owned = 1;
  return CLI_OK;
}

/* Where the temporary file goes and what it is renamed onto: path itself,
 * or the regular file a symbolic link points to.  *direct: write through. */
static int target_of(const char *cmd, const char *path, char **target, int *direct) {
  struct stat ls, st;
  *target = NULL;
  *direct = 0;
  if (lstat(path, &ls) != 0) {
    if (errno != ENOENT) return cli_fail(cmd, "-o %s: %s", path, strerror(errno));
    *target = strdup(path); /* a new file */
  } else if (S_ISLNK(ls.st_mode)) {
    if (stat(path, &st) != 0) return cli_fail(cmd, "-o %s: a symbolic link to nothing (%s)", path, strerror(errno));
    char *real = realpath(path, NULL);
    if (!real) return cli_fail(cmd, "-o %s: %s", path, strerror(errno));
    if (!S_ISREG(st.st_mode) || strncmp(real, "/proc/", 6) == 0) {
      free(real);
      *direct = 1;
      return CLI_OK;
    }
    *target = real;
  } else if (S_ISDIR(ls.st_mode)) {
    return cli_fail(cmd, "-o %s: is a directory", path);
  } else if (!S_ISREG(ls.st_mode)) {
    *direct = 1; /* a device, a FIFO, a socket: written through, never replaced */
    return CLI_OK;
  } else {
    *target = strdup(path);
  }
  if (!*target) return cli_fail(cmd, "out of memory");
  return CLI_OK;
}

int cli_out_open(const char *cmd, const char *path, cli_out *o) {
  memset(o, 0, sizeof *o);
  o->slot = -1;
  if (!path || strcmp(path, "-") == 0 || strcmp(path, "/dev/stdout") == 0) {
    o->f = stdout;
    return CLI_OK;
  }
  char *target;
  int direct, rc = target_of(cmd, path, &target, &direct);
  if (rc) return rc;
  if (direct) return open_direct(cmd, path, o);
  size_t n = strlen(target) + 16;
  o->tmp = malloc(n);
  if (!o->tmp) {
    free(target);
    return cli_fail(cmd, "out of memory");
  }
  snprintf(o->tmp, n, "%s.tmpXXXXXX", target);
  int fd = mkstemp(o->tmp);
  if (fd >= 0) {
    o->slot = slot_take(o->tmp);
    permissions(fd, target);
  }
  if (fd < 0 || !(o->f = fdopen(fd, "w"))) {
    int e = errno;
    if (fd >= 0) {
      close(fd);
      unlink(o->tmp);
      slot_free(o->slot);
    }
    free(o->tmp);
    free(target);
    memset(o, 0, sizeof *o);
    return cli_fail(cmd, "-o %s: cannot write: %s", path, strerror(e));
  }
  o->path = target;
  o->owned = 1;
  return CLI_OK;
}

void cli_out_discard(cli_out *o) {
  if (o->f && o->owned) fclose(o->f);
  if (o->tmp) unlink(o->tmp);
  slot_free(o->slot);
  free(o->tmp);
  free(o->path);
  memset(o, 0, sizeof *o);
  o->slot = -1;
}

int cli_out_finish(const char *cmd, cli_out *o) {
  if (!o->owned) { /* stdout */
    if (fflush(stdout) != 0 || ferror(stdout)) return cli_fail(cmd, "error writing standard output");
    return CLI_OK;
  }
  int werr = ferror(o->f);
  if (fclose(o->f) != 0) werr = 1;
  o->f = NULL;
  if (werr) {
    int rc = cli_fail(cmd, "-o %s: write failed", o->path ? o->path : "(output)");
    cli_out_discard(o);
    return rc;
  }
  return CLI_OK;
}

int cli_out_commit(const char *cmd, cli_out *o) {
  int rc = CLI_OK;
  if (o->tmp && rename(o->tmp, o->path) != 0) {
    rc = cli_fail(cmd, "-o %s: %s", o->path, strerror(errno));
    unlink(o->tmp);
  }
  slot_free(o->slot);
  free(o->tmp);
  free(o->path);
  memset(o, 0, sizeof *o);
  o->slot = -1;
  return rc;
}

int cli_out_close(const char *cmd, cli_out *o, int ok) {
  if (!ok) {
    if (!o->owned) fflush(stdout);
    cli_out_discard(o);
    return CLI_FAIL;
  }
  int rc = cli_out_finish(cmd, o);
  if (rc) return rc;
  return cli_out_commit(cmd, o);
}
