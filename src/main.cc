#include "cli/cli.h"

int main(int argc, char** argv) { return armbench::RunCli(argc, argv); }
