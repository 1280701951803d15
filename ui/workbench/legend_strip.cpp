#include "workbench/legend_strip.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <cmath>

#include "viewport/flow_layout.h"

namespace leggen::ui {
namespace {

// The marker of an entry, `size` px square, as the scatter draws it.
QPixmap markerPixmap(const LegendStrip::Entry& e, int size, qreal dpr) {
  QPixmap pixmap(QSize(size, size) * dpr);
  pixmap.setDevicePixelRatio(dpr);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(e.hollow ? e.color : e.color.darker(130), e.hollow ? 1.5 : 1.0));
  p.setBrush(e.hollow ? QBrush(Qt::NoBrush) : QBrush(e.color));
  const QRectF r(1.5, 1.5, size - 3.0, size - 3.0);
  if (!e.star) {
    p.drawEllipse(r);
    return pixmap;
  }
  QPainterPath star;  // five points, as Qt Charts' MarkerShapeStar
  for (int i = 0; i < 10; ++i) {
    const double angle = -M_PI / 2 + i * M_PI / 5;
    const double radius = (i % 2 ? 0.4 : 1.0) * r.width() / 2;
    const QPointF at = r.center() + QPointF(radius * std::cos(angle), radius * std::sin(angle));
    i == 0 ? star.moveTo(at) : star.lineTo(at);
  }
  star.closeSubpath();
  p.drawPath(star);
  return pixmap;
}

}  // namespace

LegendStrip::LegendStrip(QWidget* parent) : QWidget(parent), m_layout(new FlowLayout(this, 4)) {
  setObjectName("legendStrip");
  m_layout->setContentsMargins(8, 2, 8, 4);
  setAutoFillBackground(true);
  QPalette white = palette();
  white.setColor(QPalette::Window, Qt::white);  // (as the chart above it)
  white.setColor(QPalette::WindowText, QColor(40, 40, 40));
  setPalette(white);
  QFont small = font();
  small.setPointSize(9);
  setFont(small);
}

void LegendStrip::setEntries(const QList<Entry>& entries) {
  if (entries == m_entries) return;
  m_entries = entries;
  while (QLayoutItem* item = m_layout->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  const int size = fontMetrics().height() - 2;
  for (const Entry& e : entries) {
    auto* entry = new QWidget;
    auto* row = new QHBoxLayout(entry);
    row->setContentsMargins(0, 0, 6, 0);
    row->setSpacing(3);
    auto* marker = new QLabel;
    marker->setPixmap(markerPixmap(e, size, devicePixelRatioF()));
    auto* label = new QLabel(e.label);
    label->setObjectName("legendLabel");
    row->addWidget(marker);
    row->addWidget(label);
    m_layout->addWidget(entry);
  }
  updateGeometry();
}

}  // namespace leggen::ui
