// A layout that places its items left to right and starts a new row where the next one would not
// fit, so that every item stays on screen at any width (a tool bar hides what does not fit
// behind a » button instead). Its height follows its width (heightForWidth).
#pragma once

#include <QLayout>
#include <QList>

namespace leggen::ui {

class FlowLayout : public QLayout {
 public:
  /// `spacing` between items and between rows, px.
  explicit FlowLayout(QWidget* parent = nullptr, int spacing = 6);
  ~FlowLayout() override;

  void addItem(QLayoutItem* item) override;
  int count() const override { return static_cast<int>(m_items.size()); }
  QLayoutItem* itemAt(int index) const override { return m_items.value(index); }
  QLayoutItem* takeAt(int index) override;
  Qt::Orientations expandingDirections() const override { return {}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width) const override;
  QSize minimumSize() const override;
  QSize sizeHint() const override;
  void setGeometry(const QRect& rect) override;

 private:
  /// Lays the items out in `rect` (only measures when `apply` is false); the height used.
  int arrange(const QRect& rect, bool apply) const;

  QList<QLayoutItem*> m_items;
  int m_spacing;
};

}  // namespace leggen::ui
