#pragma once

#include <QCoreApplication>
#include <QString>

#include <string>

namespace passo {

// The core's warnings (English, as the JSON and the command line give them) in the reader's language, for
// the report and Review. Each known warning is matched whole, its numbers carried over; one the table does
// not know stays in English rather than being lost.
class WarningText {
  Q_DECLARE_TR_FUNCTIONS(WarningText)

 public:
  static QString of(const std::string& warning);
};

}  // namespace passo
