/* Operation names, for messages. */
#include "fuzz.h"
#include "ops.h"

const char *fz_op_name(int op)
{
#define FZ_OP_NAME(name) #name,
    static const char *names[] = {FZ_OPS(FZ_OP_NAME)};
#undef FZ_OP_NAME
    return op >= 0 && op < OP_COUNT ? names[op] : "?";
}
