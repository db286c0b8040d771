#include "io/recording_writer.h"

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>

#include <unistd.h>

#include "io/number_text.h"

namespace passo {

RecordingWriter::~RecordingWriter() {
  (void)close();
}

Result<void> RecordingWriter::open(const std::string& path, const Header& header, double flushIntervalS) {
  m_file = std::fopen(path.c_str(), "wb");
  if (m_file == nullptr) return fail(std::string("cannot create: ") + std::strerror(errno), path);
  m_path = path;
  m_syncFd = ::fileno(m_file);
  m_syncStop = false;
  m_syncRequested = false;
  m_syncThread = std::thread([this] { syncLoop(); });
  m_withMag = header.withMag;
  m_withHostTime = header.withHostTime;
  m_flushInterval = flushIntervalS;
  std::string text = "# passo-recording: 1\n";
  if (header.sampleRateHz > 0) {
    text += "# sample_rate_hz: ";
    appendNumber(text, header.sampleRateHz);
    text += '\n';
  }
  text += "# units: acc=m/s^2 gyr=rad/s";
  if (header.withMag) text += " mag=" + header.magUnit;
  text += '\n';
  if (!header.placement.empty()) text += "# placement: " + header.placement + '\n';
  if (!header.device.empty()) text += "# device: " + header.device + '\n';
  if (!header.protocol.empty()) text += "# protocol: " + header.protocol + '\n';
  if (!header.started.empty()) text += "# started: " + header.started + '\n';
  text += header.withMag ? "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z,mag_x,mag_y,mag_z,seq,device_time_s"
                         : "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z,seq,device_time_s";
  text += header.withHostTime ? ",host_time_s\n" : "\n";
  m_pending = text;
  return flush();
}

Result<void> RecordingWriter::append(const std::vector<DeviceSample>& samples, double now_s) {
  for (const DeviceSample& s : samples) {
    // time_s is the device's clock too, so dropped frames show as gaps, not jitter (interfaces.md).
    appendNumber(m_pending, s.deviceTime_s);
    for (int i = 0; i < 3; ++i) {
      m_pending += ',';
      appendNumber(m_pending, s.acc[i]);
    }
    for (int i = 0; i < 3; ++i) {
      m_pending += ',';
      appendNumber(m_pending, s.gyr[i]);
    }
    if (m_withMag) {
      const Eigen::Vector3d m = s.mag.value_or(Eigen::Vector3d::Zero());
      for (int i = 0; i < 3; ++i) {
        m_pending += ',';
        appendNumber(m_pending, m[i]);
      }
    }
    m_pending += ',';
    m_pending += std::to_string(s.seq.value_or(m_samples));
    m_pending += ',';
    appendNumber(m_pending, s.deviceTime_s);
    if (m_withHostTime) {
      m_pending += ',';
      if (s.hostTime_s) appendNumber(m_pending, *s.hostTime_s);
    }
    m_pending += '\n';
    ++m_samples;
  }
  if (!samples.empty() && m_oldestUnflushed < 0) m_oldestUnflushed = now_s;
  return flushIfDue(now_s);
}

Result<void> RecordingWriter::note(const std::string& text, double now_s) {
  m_pending += "# note: " + text + '\n';
  if (m_oldestUnflushed < 0) m_oldestUnflushed = now_s;
  return flushIfDue(now_s);
}

Result<void> RecordingWriter::flushIfDue(double now_s) {
  if (m_oldestUnflushed >= 0 && now_s - m_oldestUnflushed >= m_flushInterval) return flush();
  return {};
}

Result<void> RecordingWriter::flush() {
  if (m_file == nullptr) return fail("the recording is not open", m_path);
  if (!m_pending.empty()) {
    if (std::fwrite(m_pending.data(), 1, m_pending.size(), m_file) != m_pending.size() || std::fflush(m_file) != 0) {
      return fail(std::string("cannot write: ") + std::strerror(errno), m_path);
    }
    m_pending.clear();
  }
  // On the disk, not only in the page cache, so that a power cut loses nothing flushed; on the syncing
  // thread, so that the reader of the serial port never waits for the disk (fdatasync can take tens of
  // milliseconds). A crash of the process alone loses nothing once fflush returned.
  {
    const std::lock_guard lock(m_syncMutex);
    m_syncRequested = true;
  }
  m_syncWake.notify_one();
  m_oldestUnflushed = -1;
  return {};
}

void RecordingWriter::syncLoop() {
  std::unique_lock lock(m_syncMutex);
  while (true) {
    m_syncWake.wait(lock, [this] { return m_syncRequested || m_syncStop; });
    if (m_syncRequested) {
      m_syncRequested = false;
      const int fd = m_syncFd;
      lock.unlock();
      ::fdatasync(fd);
      lock.lock();
    } else if (m_syncStop) {
      return;
    }
  }
}

Result<void> RecordingWriter::close() {
  if (m_file == nullptr) return {};
  auto flushed = flush();
  {
    const std::lock_guard lock(m_syncMutex);
    m_syncStop = true;
  }
  m_syncWake.notify_one();
  if (m_syncThread.joinable()) m_syncThread.join();
  ::fdatasync(::fileno(m_file));  // the last lines, before the file is closed
  std::fclose(m_file);
  m_file = nullptr;
  return flushed;
}

}  // namespace passo
