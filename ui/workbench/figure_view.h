// A picture (a figure drawn earlier, as a PNG file) shown whole at the widget's size, its aspect
// kept, in place of a live chart.
#pragma once

#include <QPixmap>
#include <QWidget>

namespace leggen::ui {

class FigureView : public QWidget {
  Q_OBJECT

 public:
  explicit FigureView(QWidget* parent = nullptr);

  /// Shows the image in `path` (false if it cannot be read: the view is then empty).
  bool setFigure(const QString& path);
  QString figure() const { return m_path; }
  QSize imageSize() const { return m_image.size(); }

  QSize sizeHint() const override { return {400, 300}; }
  QSize minimumSizeHint() const override { return {120, 90}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString m_path;
  QPixmap m_image;
};

}  // namespace leggen::ui
