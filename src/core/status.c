/* status.c: status messages and exit codes, generated from the SQ_STATUS_LIST X-macro. */
#include "squeal/sq_core.h"

const char *sq_strerror(sq_status status)
{
    switch (status) {
#define SQ_STATUS_TEXT(name, code, msg) \
    case name:                          \
        return msg;
        SQ_STATUS_LIST(SQ_STATUS_TEXT)
#undef SQ_STATUS_TEXT
    default:
        return "unknown status";
    }
}

int sq_status_exit_code(sq_status status)
{
    switch (status) {
#define SQ_STATUS_CODE(name, code, msg) \
    case name:                          \
        return code;
        SQ_STATUS_LIST(SQ_STATUS_CODE)
#undef SQ_STATUS_CODE
    default:
        return 1;
    }
}
