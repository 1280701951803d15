// One line of text that takes the width it is given and never asks for more: a text too long for
// it ends in "…" (the whole text is its tooltip). So a title that changes length moves nothing
// around it.
#pragma once

#include <QWidget>

namespace leggen::ui {

class ElidedLabel : public QWidget {
  Q_OBJECT

 public:
  explicit ElidedLabel(QWidget* parent = nullptr);

  void setText(const QString& text);
  QString text() const { return m_text; }
  /// The text as drawn at the current width.
  QString shownText() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void updateToolTip();

  QString m_text;
};

}  // namespace leggen::ui
