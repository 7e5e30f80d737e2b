/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Replay driver: runs a fuzz target (linked beside it) over every file of
 * the directories given on the command line, without libFuzzer, so the
 * regression inputs in tests/data/fuzz/<target>/ run in ctest with any
 * compiler. Also feeds a few fixed inputs (empty, one byte, a NUL). */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

/* run one file; returns 1 when it was read */
static int run_file(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return 0;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  rewind(f);
  uint8_t* buf = malloc(n > 0 ? (size_t)n : 1);
  size_t got = buf ? fread(buf, 1, (size_t)(n > 0 ? n : 0), f) : 0;
  fclose(f);
  if (!buf) return 0;
  LLVMFuzzerTestOneInput(buf, got);
  free(buf);
  return 1;
}

int main(int argc, char** argv) {
  static const char* fixed[] = {"", "\n", "0", "#", "a,b\n1,2\n", "time\n"};
  for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
    LLVMFuzzerTestOneInput((const uint8_t*)fixed[i], strlen(fixed[i]));
  const uint8_t nul[2] = {0, 0};
  LLVMFuzzerTestOneInput(nul, 2);
  int files = 0;
  for (int a = 1; a < argc; a++) {
    struct stat st;
    if (stat(argv[a], &st) != 0) continue;
    if (S_ISREG(st.st_mode)) {
      files += run_file(argv[a]);
      continue;
    }
    DIR* d = opendir(argv[a]);
    if (!d) continue;
    struct dirent* e;
    while ((e = readdir(d))) {
      if (e->d_name[0] == '.') continue;
      char path[4096];
      snprintf(path, sizeof path, "%s/%s", argv[a], e->d_name);
      files += run_file(path);
    }
    closedir(d);
  }
  printf("replayed %d files and 7 fixed inputs\n", files);
  return 0;
}
