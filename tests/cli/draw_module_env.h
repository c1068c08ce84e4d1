// SPDX-License-Identifier: Apache-2.0
// `biimaps render` run in-process by a test executable loads the drawing
// module (cli/draw_module.h) that the build made, unless the environment
// already names one: the test executables do not sit where the module is
// looked for beside `biimaps`. Including this header is enough.
#ifndef BIIMAPS_TESTS_CLI_DRAW_MODULE_ENV_H_
#define BIIMAPS_TESTS_CLI_DRAW_MODULE_ENV_H_

#include <cstdlib>

namespace biimaps::cli::testing {

inline const bool kDrawModuleFromBuild =
    ::setenv("BIIMAPS_DRAW_MODULE", BIIMAPS_DRAW_MODULE_FILE, 0) == 0;

}  // namespace biimaps::cli::testing

#endif  // BIIMAPS_TESTS_CLI_DRAW_MODULE_ENV_H_
