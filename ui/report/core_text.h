#pragma once

#include <QCoreApplication>
#include <QString>

#include <string>

namespace passo {

// The core's sentences (English, as the JSON and the command line give them: warnings, why a recording has
// no analysis, the event method, the length model, the signal's name) in the reader's language, for the reports and
// Review. Each known sentence is matched whole, its numbers carried over; one the table does not know stays in English
// rather than being lost.
class CoreText {
  Q_DECLARE_TR_FUNCTIONS(CoreText)

 public:
  static QString of(const std::string& sentence);
};

}  // namespace passo
