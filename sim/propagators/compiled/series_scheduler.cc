// The thread's ensemble scheduler (flight_series.h), outside the per-ISA
// copies of flight_series.cc (cmake/MarsimIsa.cmake renames every symbol a
// copy defines): each copy's CompiledSeries::compute references these by
// their own names and so reads the one pointer sim/ensemble sets.
#include "sim/propagators/compiled/flight_series.h"

namespace marsim::taylor::compiled {

namespace {
thread_local SeriesScheduler* scheduler_of_thread = nullptr;
}  // namespace

SeriesScheduler* thread_scheduler() { return scheduler_of_thread; }
void set_thread_scheduler(SeriesScheduler* s) { scheduler_of_thread = s; }

}  // namespace marsim::taylor::compiled
