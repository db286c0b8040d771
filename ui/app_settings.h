#pragma once

#include <QString>

namespace passo {

// The user's settings, kept with QSettings (organisation "Passo", application "Passo").
class AppSettings {
 public:
  // "" means: follow the system locale. Otherwise a language code such as "it" or "de".
  [[nodiscard]] static QString language();
  static void setLanguage(const QString& code);

  [[nodiscard]] static QString lastRecordingPath();
  static void setLastRecordingPath(const QString& path);
};

}  // namespace passo
