#include "cli/cli.h"

namespace armbench {
int RunCli(int, char**) { return 0; }
}
