// CSV parse throughput on the demo walk (1.2 MB): bytes per second over the in-memory text.
#include <benchmark/benchmark.h>

#include "io/recording_csv.h"
#include "io/text_file.h"

static void BM_ParseRecordingCsv(benchmark::State& state) {
  auto text = passo::readTextFile(PASSO_RESOURCES_DIR "/demo/xio_short_walk.csv");
  if (!text) {
    state.SkipWithError(text.error().describe().c_str());
    return;
  }
  for (auto _ : state) {
    auto rec = passo::parseRecordingCsv(*text, "demo.csv");
    benchmark::DoNotOptimize(rec);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text->size()));
}
BENCHMARK(BM_ParseRecordingCsv)->Unit(benchmark::kMillisecond);
