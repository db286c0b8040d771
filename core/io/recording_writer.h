#pragma once

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "estimation/error.h"
#include "io/device_sample.h"

namespace passo {

// Writes a recording as it arrives (interfaces.md: every sample on disk within 0.5 s): the Passo
// recording CSV in SI units with `seq` and `device_time_s` columns, whole lines only, flushed to the disk
// (fdatasync, on a thread of its own so that the caller never waits for the disk) at most
// `flushIntervalS` after a sample was appended, so that after a crash or `kill -9` the file is valid up to
// its last complete line.
class RecordingWriter {
 public:
  struct Header {
    std::string device;
    std::string protocol;
    std::string placement;
    std::string started;  // ISO-8601 UTC, when the recording began (which calibration was the unit's then)
    std::string magUnit = "uT";
    bool withMag = true;
    bool withHostTime = false;  // a host_time_s column: the device clock on the host's (device_clock.h)
    double sampleRateHz = 0;    // 0: derived from time_s by readers
  };

  RecordingWriter() = default;
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  ~RecordingWriter();

  Result<void> open(const std::string& path, const Header& header, double flushIntervalS = 0.25);
  // `now_s` is the caller's clock (monotonic seconds), used for the flush deadline only.
  Result<void> append(const std::vector<DeviceSample>& samples, double now_s);
  // Writes a comment line (a gap, a reconnection) that readers keep as metadata-free notes.
  Result<void> note(const std::string& text, double now_s);
  Result<void> flushIfDue(double now_s);
  Result<void> close();
  [[nodiscard]] std::size_t samplesWritten() const { return m_samples; }

 private:
  Result<void> flush();
  void syncLoop();

  std::FILE* m_file = nullptr;
  std::string m_path;
  std::string m_pending;
  bool m_withMag = true;
  bool m_withHostTime = false;
  double m_flushInterval = 0.25;
  double m_oldestUnflushed = -1;
  std::size_t m_samples = 0;
  // The disk thread: fdatasync off the caller's thread.
  std::thread m_syncThread;
  std::mutex m_syncMutex;
  std::condition_variable m_syncWake;
  bool m_syncRequested = false;
  bool m_syncStop = false;
  int m_syncFd = -1;
};

}  // namespace passo
