// Box2D 2.4.1 times every island it solves (b2Timer in b2Island::Solve, about
// six clock reads per island per step) and has no switch to turn that off.
// With the rods mostly isolated there is about one island per rod, and the
// clock reads alone were ~10 % of a step (perf: __vdso_gettimeofday). The
// timings only fill b2World::GetProfile(), which abrods never reads.
//
// b2Timer reads the clock through gettimeofday(), which libbox2d imports from
// libc; the executable's definition below takes precedence (ELF symbol
// interposition). It stays a correct wall clock, read from the kernel's
// coarse realtime clock (a memory read in the vDSO, no hardware counter),
// so anything else that calls gettimeofday still gets the time of day, at
// the coarse clock's resolution of a few milliseconds.
#include <sys/time.h>
#include <time.h>

// Same signature as glibc's declaration in <sys/time.h> (tv is non-null there).
extern "C" int gettimeofday(struct timeval* __restrict tv, void* __restrict /*tz*/) noexcept {
  struct timespec ts;
  if (clock_gettime(CLOCK_REALTIME_COARSE, &ts) != 0) return -1;
  tv->tv_sec = ts.tv_sec;
  tv->tv_usec = ts.tv_nsec / 1000;
  return 0;
}
