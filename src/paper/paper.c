/* Values printed in Shi & Uddin (Tables 1-8, sections 3-4), and the cases
 * of its studies. */
#include <math.h>

#include "../common/internal.h"
#include "vbi/paper.h"

#define U NAN

static const vbi_paper_support supports[VBI_BC_COUNT] = {
    {VBI_BC_SS, 0, 0.45, {U, U, U, U, U}, {U, U, U, U, U}, {U, U, U, U, U}, U},
    {VBI_BC_FF,
     1,
     0.45,
     {19.91, 54.89, 107.62, 177.89, 265.74},
     {19.94, 54.84, 107.60, 178.00, 265.70},
     {19.94, 54.84, 107.60, 178.00, 265.70},
     1.656e-3},
    {VBI_BC_FS,
     1,
     0.5,
     {13.72, 44.47, 92.79, 158.68, 242.13},
     {13.78, 44.57, 92.67, 158.70, 242.20},
     {13.78, 44.57, 92.67, 158.70, 242.20},
     4.948e-3},
    {VBI_BC_CF,
     1,
     0.25,
     {3.13, 19.61, 54.92, 107.61, 177.89},
     {3.23, 19.65, 54.84, 107.60, 178.00},
     {3.23, 19.65, 54.84, 107.60, 177.70},
     2.803e-2},
};

int vbi_paper_support_get(vbi_bc bc, vbi_paper_support *out) {
  if (!out || !vbi__enum_valid(vbi_bc_enum(), (int)bc)) return VBI_EINVAL;
  *out = supports[bc];
  return VBI_SUCCESS;
}

double vbi_paper_sensor(vbi_bc bc) { return vbi__enum_valid(vbi_bc_enum(), (int)bc) ? supports[bc].sensor : NAN; }

#define FF(fv, v, m, xv, xb) \
  { NULL, VBI_BC_FF, fv, v, m, xv, xb }

static const vbi_paper_study studies[4] = {
    {"table5_vehicle_frequency",
     "Table 5: vehicle frequency study (ff)",
     4,
     {FF(5, U, U, U, U), FF(50, U, U, U, U), FF(150, U, U, U, U), FF(300, U, U, U, U)},
     {1.355e-3, U, U, 1.656e-3},
     {0.15, U, U, 0.15},
     {0.15, U, U, 0.15},
     {0.8, U, U, 12.7}},
    {"table6_speed",
     "Table 6: vehicle speed study (ff)",
     4,
     {FF(U, 8.94, U, U, U), FF(U, 17.88, U, U, U), FF(U, 26.82, U, U, U), FF(U, 35.76, U, U, U)},
     {1.656e-3, U, U, 4.043e-2},
     {0.15, U, U, 0.38},
     {0.15, U, U, 0.85},
     {12.7, U, U, 3.1}},
    {"table7_mass",
     "Table 7: vehicle mass study (ff)",
     4,
     {FF(U, U, 0.01, U, U), FF(U, U, 0.1, U, U), FF(U, U, 0.5, U, U), FF(U, U, 1.0, U, U)},
     {U, U, U, 4.179e-3},
     {U, U, U, 0.15},
     {U, U, U, 0.44},
     {12.7, U, U, 12.7}},
    {"table8_damping",
     "Table 8: vehicle damping study (ff), and the undamped case",
     5,
     {FF(U, U, U, 0.01, 0.01), FF(U, U, U, 0.05, 0.01), FF(U, U, U, 0.1, 0.01), FF(U, U, U, 0.5, 0.01),
      FF(U, U, U, 0, 0)},
     {1.841e-3, U, U, 1.569e-3, 3.436e-3},
     {U, U, U, 0.15, U},
     {U, U, U, 0.44, U},
     {22.9, U, U, 7.3, U}},
};

int vbi_paper_study_get(int table, const vbi_paper_study **out) {
  if (!out || table < 5 || table > 8) return VBI_EINVAL;
  *out = &studies[table - 5];
  return VBI_SUCCESS;
}

static const vbi_paper_case decoupling[] = {
    {"ff baseline", VBI_BC_FF, U, U, U, U, U},   {"fs baseline", VBI_BC_FS, U, U, U, U, U},
    {"cf baseline", VBI_BC_CF, U, U, U, U, U},   {"ff undamped", VBI_BC_FF, U, U, U, 0, 0},
    {"ff fv 5 Hz", VBI_BC_FF, 5, U, U, U, U},    {"ff v 35.76 m/s", VBI_BC_FF, U, 35.76, U, U, U},
    {"ff mv 1%", VBI_BC_FF, U, U, 0.01, U, U},   {"ff mv 100%", VBI_BC_FF, U, U, 1.0, U, U},
    {"ff xi_v 0.5", VBI_BC_FF, U, U, U, 0.5, U},
};

int vbi_paper_decoupling_cases(const vbi_paper_case **out, size_t *n) {
  if (!out || !n) return VBI_EINVAL;
  *out = decoupling;
  *n = sizeof decoupling / sizeof decoupling[0];
  return VBI_SUCCESS;
}
