// The Robot panel: a form for every field of the robot file, grouped (body, legs, segments,
// joints, motors, materials), with units and ranges. It edits only through RobotDocument::edit
// and shows each problem of the spec at its field. Every dimension evolution can design
// (designDimensions) has a switch beside its value that makes it a range [min, max], shown under
// the value (co-design: leggen/robot/robot_design.h, docs/robot-file.md).
#pragma once

#include <QWidget>

#include <functional>
#include <vector>

#include "workbench/robot_document.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGridLayout;
class QLabel;
class QLineEdit;
class QSpinBox;
class QAction;
class QToolButton;
class QVBoxLayout;
class QHBoxLayout;

namespace leggen::ui {

class RobotPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RobotPanel(RobotDocument* document, QWidget* parent = nullptr);

  /// Problems of the current spec (as last shown), empty when it can be walked.
  const std::vector<SpecProblem>& problems() const { return m_problems; }
  /// The error text shown at the row of `path` (empty if none); for tests.
  QString errorAt(const QString& path) const;
  /// The line that says how many design genes the robot has; for tests.
  QString designSummary() const;

 signals:
  void validityChanged(bool valid);
  void presetRequested(const QString& name);

 private:
  using DoubleRef = std::function<double&(RobotSpec&)>;
  struct Row {
    QString path;
    QLabel* error = nullptr;
    std::vector<QWidget*> editors;
    QHBoxLayout* values = nullptr;  // the editors and the unit
    QVBoxLayout* lines = nullptr;   // the values, then the range lines under them
    QString unit;
    QLabel* unitLabel = nullptr;
    QToolButton* rangeButton = nullptr;  // ↔: its dimensions' switches (a menu when several)
  };
  // A dimension's switch to a range (a checkable action of its row's ↔ button), and the range's
  // line under its row (shown when on).
  struct RangeControl {
    std::string dimension;  // a designDimensions() key, e.g. "legs.thigh.size.y"
    QString rowPath;        // the row it sits in, e.g. "legs.thigh.size"
    QWidget* value = nullptr;
    QAction* toggle = nullptr;
    QWidget* line = nullptr;
    QDoubleSpinBox* min = nullptr;
    QDoubleSpinBox* max = nullptr;
  };
  // Where a problem is shown: the row, and the range's dimension when it is about a range.
  struct ProblemPlace {
    QString rowPath;
    std::string dimension;
    QString message;
  };

  void refresh();
  void showProblems();
  /// Shows the preset the document is, exactly, or none (a robot of its own).
  void layOutHipBoxes();
  QString meaningOf(const std::string& dimension) const;
  void followDocument();
  QDoubleSpinBox* doubleEditor(const QString& key, const QString& label, DoubleRef ref, double lo, double hi,
                               int decimals, double step);
  void addRow(QFormLayout* form, const QString& label, const QString& path, std::vector<QWidget*> editors,
              const QString& unit, const QString& tip);
  void addSizeRow(QFormLayout* form, const QString& label, const QString& path,
                  std::function<Vec3&(RobotSpec&)> ref);
  void addMassRow(QFormLayout* form, const QString& path, std::function<double&(RobotSpec&)> ref);
  void addLimitsRow(QFormLayout* form, const QString& label, const QString& path,
                    std::function<std::array<double, 2>&(RobotSpec&)> ref);
  /// The design group: the number of design genes and the masses rule.
  QWidget* designGroup();
  /// A range switch beside the value box of each dimension the engine can design.
  void addRangeControls();
  void addRangeControl(Row& row, QDoubleSpinBox* value, const std::string& dimension, const QString& what);
  void addRangeButton(Row& row);
  void refreshRanges();
  ProblemPlace placeOf(const SpecProblem& problem) const;

  RobotDocument* m_document;
  std::vector<std::pair<QString, std::string>> m_presetTexts;  // name, canonical robot file text
  std::vector<Row> m_rows;
  std::vector<std::function<void()>> m_refreshers;  // each puts the spec's value in an editor
  std::vector<SpecProblem> m_problems;
  QLabel* m_summary = nullptr;
  QComboBox* m_presets = nullptr;
  QLineEdit* m_name = nullptr;
  QSpinBox* m_legCount = nullptr;
  QComboBox* m_pawMode = nullptr;
  std::vector<QDoubleSpinBox*> m_attachX;
  QGridLayout* m_attachGrid = nullptr;  // the pairs' hip x boxes
  std::vector<QWidget*> m_pawEditors;
  std::vector<RangeControl> m_ranges;
  QLabel* m_designSummary = nullptr;
  QComboBox* m_masses = nullptr;
  QFormLayout* m_designForm = nullptr;
};

}  // namespace leggen::ui
