/* dyn_cli.h: what the lumped-model commands (simulate, stability, sweep) share. */
#ifndef SQ_DYN_CLI_H
#define SQ_DYN_CLI_H

#include "cli.h"
#include "squeal/sq_dyn.h"

/* Load and validate the model of cli->args[0] (cli/cmd_simulate.c); returns an exit code. */
int sq_cli_dyn_load(sq_cli *cli, sq_dyn_model **model);
/* Load the model, hand it to analyse (which runs, writes and reports, returning an exit
 * code) and free it: the body of simulate and stability (cli/cmd_simulate.c). */
int sq_cli_dyn_run(sq_cli *cli, int (*analyse)(sq_cli *cli, const sq_dyn_model *model));

#endif
