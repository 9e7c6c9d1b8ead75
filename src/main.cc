// SPDX-License-Identifier: MIT
#include <malloc.h>

#include "cli/cli.h"

int main(int argc, char** argv) {
  // A fixed mmap threshold (glibc's default before it adapts): every run allocates and frees
  // MuJoCo data of a few hundred KiB; with the adaptive threshold those come from the heap and,
  // interleaved with the small results every finished run keeps, fragment it, so an ensemble's
  // resident size grew with its replicate count (~0.7 MB per replicate).
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  return armbench::RunCli(argc, argv);
}
