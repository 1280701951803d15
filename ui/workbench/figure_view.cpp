#include "workbench/figure_view.h"

#include <QPainter>

namespace leggen::ui {

FigureView::FigureView(QWidget* parent) : QWidget(parent) {
  setAutoFillBackground(true);
  QPalette p = palette();
  p.setColor(QPalette::Window, Qt::white);
  setPalette(p);
}

bool FigureView::setFigure(const QString& path) {
  m_image = QPixmap(path);
  m_path = m_image.isNull() ? QString() : path;
  setToolTip(m_path);
  update();
  return !m_image.isNull();
}

void FigureView::paintEvent(QPaintEvent*) {
  if (m_image.isNull()) return;
  QPainter painter(this);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  const QSize fitted = m_image.size().scaled(size(), Qt::KeepAspectRatio);
  const QRect target(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
  painter.drawPixmap(target, m_image);
}

}  // namespace leggen::ui
