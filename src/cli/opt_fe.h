/* What vbi fe and vbi plot fe share: the --car spec and the --spans deck. */
#ifndef VBI_CLI_FE_H
#define VBI_CLI_FE_H

#include "cmd.h"
#include "model.h"
#include "vbi/fe.h"

/* --car ktx|MV,IV,MS,IS,MW,K1,C1,K2,C2,LV,LW into *car and its vehicle
 * (wheel loads from g).  CLI_OK or CLI_USAGE after the message. */
int cli_fe_car(const cli_command *c, const char *spec, double g, vbi_fe_car *car, vbi_fe_vehicle *v);
/* --spans: at most VBI_FE_SPANS_MAX, not with --L; the model's L becomes the
 * first span's (before its checks, which cover the road).  CLI_OK or
 * CLI_USAGE. */
int cli_fe_spans(const cli_command *c, const cli_list *spans, cli_model *m);

#endif
