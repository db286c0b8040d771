#pragma once

#include <QDialog>
#include <QStringList>

#include <array>

#include "io/mapped_csv.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace passo {

// File > Import another CSV layout: which of a file's columns hold each channel's x, y and z, in which
// units, and how its samples are timed (a time column, or rows at a fixed rate); where the sensor was worn.
// It opens on the mapping guessed from the names and the values (guessCsvMapping), for the clinician or
// researcher to check; OK is enabled once the accelerometer and the gyroscope are mapped.
class CsvMappingDialog : public QDialog {
  Q_OBJECT

 public:
  CsvMappingDialog(const QStringList& columns, const CsvMapping& guess, QWidget* parent = nullptr);

  [[nodiscard]] CsvMapping mapping() const;
  [[nodiscard]] QString placement() const;  // empty: not known
  // The choices, for tests and for setting them from code.
  [[nodiscard]] QComboBox* columnBox(int channel, int axis) const { return m_axes[channel][axis]; }
  [[nodiscard]] QComboBox* unitBox(int channel) const { return m_units[channel]; }
  [[nodiscard]] QComboBox* timeBox() const { return m_time; }
  [[nodiscard]] QDoubleSpinBox* rateBox() const { return m_rate; }
  [[nodiscard]] QComboBox* placementBox() const { return m_placement; }

 private:
  void updateAcceptable();

  std::array<std::array<QComboBox*, 3>, 3> m_axes{};  // accelerometer, gyroscope, magnetometer; x, y, z
  std::array<QComboBox*, 3> m_units{};
  QComboBox* m_time = nullptr;
  QComboBox* m_timeUnit = nullptr;
  QDoubleSpinBox* m_rate = nullptr;
  QComboBox* m_placement = nullptr;
  QLabel* m_missing = nullptr;
  QPushButton* m_ok = nullptr;
};

}  // namespace passo
