#pragma once

#include <QLayout>
#include <QList>

namespace passo {

// Widgets side by side that wrap onto the next row when the width runs out, as words in a paragraph: a
// button bar whose labels are longer in Italian or German than in English still fits a laptop's screen
// (Review's bar needed 1300-1600 px in one row). The minimum width is the widest item's.
class FlowLayout : public QLayout {
 public:
  explicit FlowLayout(QWidget* parent = nullptr, int spacing = 6);
  ~FlowLayout() override;

  void addItem(QLayoutItem* item) override;
  [[nodiscard]] int count() const override { return static_cast<int>(m_items.size()); }
  [[nodiscard]] QLayoutItem* itemAt(int index) const override { return m_items.value(index); }
  QLayoutItem* takeAt(int index) override;
  [[nodiscard]] Qt::Orientations expandingDirections() const override { return {}; }
  [[nodiscard]] bool hasHeightForWidth() const override { return true; }
  [[nodiscard]] int heightForWidth(int width) const override;
  [[nodiscard]] QSize minimumSize() const override;
  [[nodiscard]] QSize sizeHint() const override;  // all in one row
  void setGeometry(const QRect& rect) override;

 private:
  // Lays the visible items out in rows within `rect` (placing them when `place`); the height used.
  int arrange(const QRect& rect, bool place) const;

  QList<QLayoutItem*> m_items;
  int m_spacing;
};

}  // namespace passo
