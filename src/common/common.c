/* Status strings and support-condition names. */
#include "vbi/common.h"

#include <string.h>

const char *vbi_strerror(int status) {
  switch (status) {
  case VBI_SUCCESS: return "success";
  case VBI_EINVAL: return "invalid argument";
  case VBI_ENOMEM: return "out of memory or request too large";
  case VBI_ENOCONV: return "iteration did not converge";
  case VBI_ERANGE: return "result out of range";
  case VBI_EIO: return "input/output error";
  case VBI_EFORMAT: return "malformed input";
  case VBI_ENOTFOUND: return "not found";
  default: return "unknown error";
  }
}

static const char *const bc_names[VBI_BC_COUNT] = {"ss", "ff", "fs", "cf"};
static const char *const bc_descr[VBI_BC_COUNT] = {
    "simply supported (pinned-pinned)", "fixed-fixed",
    "fixed-simply supported (fixed at x=0, pinned at x=L)",
    "cantilever (fixed at x=0, free at x=L)"};

int vbi_bc_parse(const char *name, vbi_bc *bc) {
  if (!name || !bc) return VBI_EINVAL;
  for (int i = 0; i < VBI_BC_COUNT; i++) {
    if (strcmp(name, bc_names[i]) == 0) {
      *bc = (vbi_bc)i;
      return VBI_SUCCESS;
    }
  }
  return VBI_EINVAL;
}

const char *vbi_bc_name(vbi_bc bc) {
  return ((int)bc >= 0 && (int)bc < VBI_BC_COUNT) ? bc_names[bc] : "?";
}

const char *vbi_bc_describe(vbi_bc bc) {
  return ((int)bc >= 0 && (int)bc < VBI_BC_COUNT) ? bc_descr[bc] : "?";
}
