// passo-cli batch DIR --out DIR2 [--jobs N] [--shard i/N] [--calibration cal.json] [--force]
// Every recording (*.csv, in DIR and its subfolders) of a cohort, analysed on a pool of threads: DIR2
// mirrors DIR with NAME.json (the analysis) and NAME.strides.csv for each, and a cohort summary CSV with
// one row per recording, failures included with their reason. Already-analysed recordings (their JSON is
// newer than the recording) are skipped, so an interrupted batch resumes where it stopped. A walk recorded
// with both feet at once (`<time>-foot_left.csv` beside `<time>-foot_right.csv`: io/recording_pair.h) is
// analysed as `analyze --other-foot` would: each foot's row has the left / right comparison. (A shank's
// thigh is not joined: the double-segment model needs the leg's lengths, which a batch does not have.)
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <numeric>
#include <thread>
#include <vector>

#include "analysis_run.h"
#include "commands.h"
#include "io/json_util.h"
#include "io/recording_pair.h"
#include "io/summary_csv.h"
#include "io/text_file.h"

namespace fs = std::filesystem;

namespace passo::cli {

namespace {

enum class Outcome { Analysed, Skipped, Failed };

struct Item {
  fs::path input;
  std::string name;  // relative to DIR, '/'-separated: the recording's name in the summary
  fs::path json;
  fs::path strides;
  fs::path calibration;                       // empty: nominal gains
  std::optional<RecordingPartner> otherFoot;  // the other foot of the same walk
  fs::path otherFootCalibration;
  Outcome outcome = Outcome::Failed;
  std::string message;
  std::string caveat;  // analysed, but not as asked: the other foot could not be used, and why
  nlohmann::ordered_json summary;
  nlohmann::ordered_json symmetry;  // null without a left / right comparison
};

struct Shard {
  std::size_t index = 0;  // 0-based
  std::size_t count = 1;
};

// "i/N" with 1 <= i <= N, as a job array numbers its tasks.
std::optional<Shard> parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  try {
    std::size_t used = 0;
    const unsigned long i = std::stoul(text.substr(0, slash), &used);
    if (used != slash) return std::nullopt;
    const unsigned long n = std::stoul(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1 || i < 1 || i > n) return std::nullopt;
    return Shard{i - 1, n};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The cohort's recordings in a stable order (so that shards split the same list on every machine).
std::vector<fs::path> findRecordings(const fs::path& dir, const fs::path& outDir) {
  std::vector<fs::path> found;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied);
       it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && fs::equivalent(it->path(), outDir)) {
      it.disable_recursion_pending();  // the output folder may sit inside the cohort's folder
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".csv") found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// A calibration beside the recording (NAME.calibration.json) is this unit's; else the batch's.
fs::path calibrationOf(const fs::path& recording, const std::string& batchCalibration) {
  fs::path sidecar = recording;
  sidecar.replace_extension(".calibration.json");
  if (fs::exists(sidecar)) return sidecar;
  return batchCalibration;
}

Item makeItem(const fs::path& input, const fs::path& dir, const fs::path& outDir, const std::string& calibration) {
  Item item;
  item.input = input;
  const fs::path rel = input.lexically_relative(dir);
  item.name = rel.generic_string();
  fs::path base = outDir / rel;
  base.replace_extension();
  item.json = base.string() + ".json";
  item.strides = base.string() + ".strides.csv";
  item.calibration = calibrationOf(input, calibration);
  item.otherFoot = recordingPartner(input);
  if (item.otherFoot && !item.otherFoot->placement.starts_with("foot_")) item.otherFoot.reset();
  if (item.otherFoot) item.otherFootCalibration = calibrationOf(item.otherFoot->path, calibration);
  return item;
}

// The summary of an earlier run, if its JSON is newer than the recording (and the other foot's) and readable.
bool loadEarlierResult(Item& item) {
  std::error_code ec;
  if (!fs::exists(item.json, ec) || fs::last_write_time(item.json, ec) < fs::last_write_time(item.input, ec)) {
    return false;
  }
  if (item.otherFoot && fs::last_write_time(item.json, ec) < fs::last_write_time(item.otherFoot->path, ec))
    return false;
  auto text = readTextFile(item.json.string());
  if (!text) return false;
  auto json = parseJson(*text, item.json.string());
  if (!json || !json->contains("summary")) return false;
  item.summary = (*json)["summary"];
  if (json->contains("symmetry")) item.symmetry = (*json)["symmetry"];
  return true;
}

// The recording's analysis with the other foot's when there is one. An other foot that cannot be used
// (unreadable, another placement inside than its name says, no strides) leaves this foot analysed alone,
// and `note` says why (in the summary's message cell); the other foot's own row reports its own failure.
Result<AnalysisRun> analyseWithOtherFoot(const Item& item, std::string& note) {
  const std::string walk = item.input.string();
  std::string placement;
  auto si = siRecordingFile(walk, item.calibration.string(), "", placement);
  if (!si) return tl::unexpected(si.error());
  auto run = analyzeRecording(*si, placement, {}, walk);
  if (!run || !run->foot || !item.otherFoot) return run;
  auto other = analyzeOtherFoot(item.otherFoot->path.string(), item.otherFootCalibration.string(), *si, placement, "");
  if (other) {
    run->setOtherFoot(std::move(*other));
  } else {
    note = "analysed without the other foot: " + other.error().describe();
  }
  return run;
}

void analyse(Item& item) {
  auto run = analyseWithOtherFoot(item, item.caveat);
  if (!run) {
    item.message = run.error().describe();
    std::error_code ec;  // an earlier result of a recording that now fails must not stay behind
    fs::remove(item.json, ec);
    fs::remove(item.strides, ec);
    return;
  }
  if (auto ok = writeAnalysisOutputs(*run, item.input.string(), item.json.string(), item.strides.string()); !ok) {
    item.message = ok.error().describe();
    return;
  }
  auto json = run->json(item.input.string());
  item.summary = json["summary"];
  item.symmetry = json["symmetry"];
  item.outcome = Outcome::Analysed;
  item.message = run->describe() + (item.caveat.empty() ? "" : "; " + item.caveat);
}

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Analysed: return "analysed";
    case Outcome::Skipped: return "skipped";
    case Outcome::Failed: return "failed";
  }
  return "";
}

std::string summaryCsv(const std::vector<Item>& items) {
  std::string out = "recording,status,message," + summaryCsvHeader() + "\n";
  for (const Item& item : items) {
    out += csvText(item.name) + "," + outcomeName(item.outcome) + "," +
           csvText(item.outcome == Outcome::Failed ? item.message : item.caveat) + "," +
           summaryCsvCells(item.summary, item.symmetry) + "\n";
  }
  return out;
}

}  // namespace

int batch(const BatchOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec)) return badInput(o.dir + ": not a folder");
  Shard shard;
  if (!o.shard.empty()) {
    auto parsed = parseShard(o.shard);
    if (!parsed) return badInput("--shard '" + o.shard + "': expected i/N with 1 <= i <= N");
    shard = *parsed;
  }
  fs::create_directories(o.out, ec);
  if (ec || !fs::is_directory(o.out)) return badInput(o.out + ": cannot create the output folder: " + ec.message());
  const fs::path dir = fs::canonical(o.dir);
  const fs::path outDir = fs::canonical(o.out);

  std::vector<Item> items;
  const std::vector<fs::path> recordings = findRecordings(dir, outDir);
  for (std::size_t k = 0; k < recordings.size(); ++k) {
    if (k % shard.count != shard.index) continue;
    items.push_back(makeItem(recordings[k], dir, outDir, o.calibration));
    fs::create_directories(items.back().json.parent_path(), ec);
  }
  if (items.empty())
    return badInput(o.dir + ": no recordings (*.csv) found" + (o.shard.empty() ? "" : " in this shard"));

  // The pool: each thread takes the next recording until none is left; the largest go first so that no
  // thread is left with a long one at the end (longest-processing-time-first). Analyses share nothing.
  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<std::uintmax_t> sizes(items.size());
  for (std::size_t k = 0; k < items.size(); ++k) sizes[k] = fs::file_size(items[k].input, ec);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sizes[a] > sizes[b]; });
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress;
  auto work = [&] {
    for (std::size_t k = next++; k < items.size(); k = next++) {
      Item& item = items[order[k]];
      if (!o.force && loadEarlierResult(item)) {
        item.outcome = Outcome::Skipped;
        item.message = "analysed before";
      } else {
        analyse(item);
      }
      const std::lock_guard lock(progress);
      std::cerr << "passo-cli: [" << ++done << "/" << items.size() << "] " << item.name << ": "
                << outcomeName(item.outcome) << " (" << item.message << ")\n";
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(o.jobs, 1)), items.size());
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
  }

  const std::string summaryName = o.shard.empty() ? "cohort_summary.csv"
                                                  : "cohort_summary.shard-" + std::to_string(shard.index + 1) + "-of-" +
                                                        std::to_string(shard.count) + ".csv";
  const fs::path summaryPath = outDir / summaryName;
  if (auto ok = writeFileAtomically(summaryPath.string(), summaryCsv(items)); !ok) {
    return badInput(ok.error().describe());
  }
  const auto count = [&](Outcome outcome) {
    return std::count_if(items.begin(), items.end(), [&](const Item& i) { return i.outcome == outcome; });
  };
  std::cerr << "passo-cli: " << items.size() << " recordings: " << count(Outcome::Analysed) << " analysed, "
            << count(Outcome::Skipped) << " skipped (analysed before), " << count(Outcome::Failed)
            << " failed; summary in " << summaryPath.string() << "\n";
  for (const Item& item : items) {
    if (item.outcome == Outcome::Failed) std::cerr << "passo-cli: failed: " << item.message << "\n";
  }
  return count(Outcome::Failed) == 0 ? kExitOk : kExitBadInput;
}

}  // namespace passo::cli
