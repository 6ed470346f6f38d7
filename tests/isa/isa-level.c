/* isa-level.c — the clone HDEM_HOT's resolver picks on this CPU: prints "x86-64-v4",
 * "x86-64-v3" or "default" (tests/test_isa.py skips when the baseline is all there is).
 * GCC's resolver for target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4") picks
 * the highest level __builtin_cpu_supports reports. */
#include <stdio.h>

int
main(void)
{
  __builtin_cpu_init();
  const char *level = __builtin_cpu_supports("x86-64-v4")   ? "x86-64-v4"
                      : __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3"
                                                            : "default";
  puts(level);
  return 0;
}
