// A chart's legend in rows under the chart, for a chart too narrow for a legend at its side: a
// column of entries there took a quarter of the scatter's width in the 1280-px window's charts
// panel. Each entry is a marker (a dot or a star, filled or hollow) in its colour and a label.
#pragma once

#include <QColor>
#include <QList>
#include <QString>
#include <QWidget>

namespace leggen::ui {

class FlowLayout;

class LegendStrip : public QWidget {
  Q_OBJECT

 public:
  struct Entry {
    QString label;
    QColor color;
    bool star = false;    // (else a dot)
    bool hollow = false;  // drawn as an outline
    bool operator==(const Entry&) const = default;
  };

  explicit LegendStrip(QWidget* parent = nullptr);
  /// The entries shown, in rows (rebuilt only when they change: a live run sets them often).
  void setEntries(const QList<Entry>& entries);
  const QList<Entry>& entries() const { return m_entries; }

 private:
  FlowLayout* m_layout;
  QList<Entry> m_entries;
};

}  // namespace leggen::ui
