/* libFuzzer target: the reader and the evaluator over any text (seed it with the
 * conformance cases). See harness.h for what is checked. */
#include "harness.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc; (void)argv;
    fz_init();
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_run_text((const char *)data, size);
    return 0;
}
