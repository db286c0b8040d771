// Strapdown + zero-velocity trajectory of the demo walk: ns per sample (items per second).
#include <benchmark/benchmark.h>

#include "estimation/foot_trajectory.h"
#include "io/recording_csv.h"

static void BM_TrackFoot(benchmark::State& state) {
  auto raw = passo::readRecordingCsv(PASSO_RESOURCES_DIR "/demo/xio_short_walk.csv");
  if (!raw) {
    state.SkipWithError(raw.error().describe().c_str());
    return;
  }
  auto si = passo::toSi(*raw);
  for (auto _ : state) {
    auto path = passo::trackFoot(*si);
    benchmark::DoNotOptimize(path);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(si->size()));
}
BENCHMARK(BM_TrackFoot)->Unit(benchmark::kMillisecond);
