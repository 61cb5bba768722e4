/* Values printed in Shi & Uddin (Tables 1-4, section 3). */
#include "vbi/study.h"

static const vbi_study_paper_baseline paper[3] = {
    {VBI_BC_FF, 0.45, {19.91, 54.89, 107.62, 177.89, 265.74},
     {19.94, 54.84, 107.60, 178.00, 265.70}, {19.94, 54.84, 107.60, 178.00, 265.70}, 1.656e-3},
    {VBI_BC_FS, 0.5, {13.72, 44.47, 92.79, 158.68, 242.13},
     {13.78, 44.57, 92.67, 158.70, 242.20}, {13.78, 44.57, 92.67, 158.70, 242.20}, 4.948e-3},
    {VBI_BC_CF, 0.25, {3.13, 19.61, 54.92, 107.61, 177.89},
     {3.23, 19.65, 54.84, 107.60, 178.00}, {3.23, 19.65, 54.84, 107.60, 177.70}, 2.803e-2},
};

int vbi_study_paper(vbi_bc bc, vbi_study_paper_baseline *out) {
  if (!out) return VBI_EINVAL;
  for (int i = 0; i < 3; i++)
    if (paper[i].bc == bc) {
      *out = paper[i];
      return VBI_SUCCESS;
    }
  return VBI_ENOTFOUND;
}
