/* vbi/paper.h: the reference data of Shi & Uddin (the seed paper), in one
 * place: its sensor points, the values it prints in Tables 1-8, and the
 * cases of its parameter studies.  The toolkit's defaults, its benchmark
 * tables (vbi tables) and its tests read them from here.
 */
#ifndef VBI_PAPER_H
#define VBI_PAPER_H

#include <stddef.h>

#include "vbi/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One support of the paper's section 3.  The paper does not treat ss: its
 * entry has printed = 0, NaN values and the sensor 0.45 L (mid-span is a
 * node of every even mode). */
typedef struct {
  vbi_bc bc;
  int printed;                  /* 1 when the paper prints this support */
  double sensor;                /* the bridge sensor, fraction of L: ff 0.45, fs 0.5, cf 0.25 */
  double f_table1[5];           /* Table 1: natural frequencies, Hz */
  double bridge[5], vehicle[5]; /* Tables 2-4: identified from bridge and vehicle, Hz */
  double max_av;                /* section 3: max |a_v|, m/s^2 */
} vbi_paper_support;

/* Every support, ss included: VBI_EINVAL only for an invalid bc. */
int vbi_paper_support_get(vbi_bc bc, vbi_paper_support *out);
/* The sensor point of a support (fraction of L); NaN for an invalid bc. */
double vbi_paper_sensor(vbi_bc bc);

/* A scenario of the paper: the baseline with some parameters changed (NaN
 * keeps the baseline's).  mv_frac is the vehicle mass as a fraction of the
 * bridge mass mbar L. */
typedef struct {
  const char *name;
  vbi_bc bc;
  double fv, v, mv_frac, xi_v, xi_b;
} vbi_paper_case;

/* A parameter study of the paper's section 4 (Tables 5-8, ff), with what
 * it prints per row (NaN where it prints nothing). */
typedef struct {
  const char *name;  /* file name in tables/ */
  const char *title; /* the table's caption */
  int rows;
  vbi_paper_case row[5];
  double max_av[5];                     /* m/s^2 */
  double bridge_err[5], vehicle_err[5]; /* largest |error| over modes 1-5, % */
  double psd_drop[5];                   /* the PSD attenuation it prints, % */
} vbi_paper_study;

/* Table number 5..8; VBI_EINVAL otherwise. */
int vbi_paper_study_get(int table, const vbi_paper_study **out);

/* The cases of the decoupling table (vbi tables, table 9): the three
 * supports' baselines and the extremes of the parameter studies. */
int vbi_paper_decoupling_cases(const vbi_paper_case **out, size_t *n);

#ifdef __cplusplus
}
#endif
#endif
