#include "out.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "opts.h"

/* mkstemp makes 0600 files; outputs get the usual 0666 & ~umask. */
void cli_out_permissions(int fd) {
  mode_t u = umask(0);
  umask(u);
  fchmod(fd, 0666 & ~u);
}

int cli_out_open(const char *cmd, const char *path, cli_out *o) {
  o->f = NULL;
  o->path = NULL;
  o->tmp = NULL;
  if (!path || strcmp(path, "-") == 0) {
    o->f = stdout;
    return CLI_OK;
  }
  size_t n = strlen(path) + 16;
  o->path = strdup(path);
  o->tmp = malloc(n);
  if (!o->path || !o->tmp) {
    free(o->path);
    free(o->tmp);
    fprintf(stderr, "vbi %s: out of memory\n", cmd);
    return CLI_FAIL;
  }
  snprintf(o->tmp, n, "%s.tmpXXXXXX", path);
  int fd = mkstemp(o->tmp);
  if (fd >= 0) cli_out_permissions(fd);
  if (fd < 0 || !(o->f = fdopen(fd, "w"))) {
    fprintf(stderr, "vbi %s: -o %s: cannot write: %s\n", cmd, path, strerror(errno));
    if (fd >= 0) {
      close(fd);
      unlink(o->tmp);
    }
    free(o->path);
    free(o->tmp);
    o->path = o->tmp = NULL;
    return CLI_FAIL;
  }
  return CLI_OK;
}

int cli_out_close(const char *cmd, cli_out *o, int ok) {
  int rc = CLI_OK;
  if (!o->path) { /* stdout */
    if (fflush(stdout) != 0 || ferror(stdout)) {
      fprintf(stderr, "vbi %s: error writing standard output\n", cmd);
      rc = CLI_FAIL;
    }
    return ok ? rc : CLI_FAIL;
  }
  int werr = ferror(o->f);
  if (fclose(o->f) != 0) werr = 1;
  if (ok && werr) {
    fprintf(stderr, "vbi %s: -o %s: write failed\n", cmd, o->path);
    rc = CLI_FAIL;
  }
  if (ok && !werr) {
    if (rename(o->tmp, o->path) != 0) {
      fprintf(stderr, "vbi %s: -o %s: %s\n", cmd, o->path, strerror(errno));
      rc = CLI_FAIL;
    }
  } else {
    rc = CLI_FAIL;
  }
  if (rc != CLI_OK) unlink(o->tmp);
  free(o->path);
  free(o->tmp);
  o->path = o->tmp = NULL;
  return rc;
}
