/* commands.c: the table of squeal's subcommands.  Each command lives in cli/cmd_<name>.c. */
#include "cli.h"

extern const sq_cli_command sq_cmd_modes;
extern const sq_cli_command sq_cmd_fit;

const sq_cli_command *const sq_cli_commands[] = {
    &sq_cmd_modes,
    &sq_cmd_fit,
    NULL,
};
