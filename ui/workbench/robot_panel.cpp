#include "workbench/robot_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <memory>

#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"
#include "workbench/design_ranges.h"
#include "workbench/form_panel.h"
#include "workbench/robot_presets.h"

namespace leggen::ui {

namespace {

// A spin box's text field has an undo of its own, which would take Ctrl+Z from the window while
// it has the focus; every edit is already a step of the robot's undo stack, so the keys go there.
class UndoKeysToDocument : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::ShortcutOverride) {
      const auto* key = static_cast<QKeyEvent*>(event);
      const QKeyCombination pressed = key->keyCombination();
      for (const QKeyCombination undoKey :
           {Qt::CTRL | Qt::Key_Z, Qt::CTRL | Qt::SHIFT | Qt::Key_Z, Qt::CTRL | Qt::Key_Y})
        if (pressed == undoKey) {
          event->ignore();  // not taken by the field: the window's Undo/Redo shortcut fires
          return true;
        }
    }
    return QObject::eventFilter(watched, event);
  }
};

void leaveUndoKeysToTheDocument(QAbstractSpinBox* spin) {
  auto* filter = new UndoKeysToDocument(spin);
  spin->installEventFilter(filter);
  if (auto* text = spin->findChild<QLineEdit*>()) text->installEventFilter(filter);
}

constexpr int kMaxPairs = 4;            // legs.count is at most 8
constexpr int kNarrowNumberWidth = 58;  // px: "0.450" and the arrows

// Hips of `pairs` leg pairs spread evenly along a body `length` long, front to back.
std::vector<double> spreadPairs(int pairs, double length) {
  std::vector<double> x;
  const double reach = 0.39 * length;  // TetraL3J: 0.175 m of 0.45 m
  for (int p = 0; p < pairs; ++p) x.push_back(pairs == 1 ? 0.0 : reach - 2.0 * reach * p / (pairs - 1));
  return x;
}

bool pathMatches(const QString& problemPath, const QString& rowPath) {
  return problemPath == rowPath || problemPath.startsWith(rowPath + "[") ||
         problemPath.startsWith(rowPath + ".");
}

}  // namespace

RobotPanel::RobotPanel(RobotDocument* document, QWidget* parent) : QWidget(parent), m_document(document) {
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(6, 6, 6, 6);

  // Presets.
  auto* presetRow = new QHBoxLayout;
  m_presets = new QComboBox;
  m_presets->setObjectName("robotPreset");
  m_presets->addItems(robotPresetNames());
  m_presets->setCurrentText(defaultRobotPreset());
  m_presets->setToolTip(tr("The four robots of the paper; empty when the robot is none of them"));
  m_presets->setPlaceholderText(tr("(a robot of its own)"));
  for (const QString& name : robotPresetNames())
    m_presetTexts.emplace_back(name, robotToJsonText(robotPreset(name)));
  auto* apply = new QPushButton(tr("Load preset"));
  apply->setObjectName("loadPreset");
  connect(m_presets, &QComboBox::currentIndexChanged, apply,
          [apply](int index) { apply->setEnabled(index >= 0); });
  connect(apply, &QPushButton::clicked, this, [this] { emit presetRequested(m_presets->currentText()); });
  presetRow->addWidget(new QLabel(tr("Preset")));
  presetRow->addWidget(m_presets, 1);
  presetRow->addWidget(apply);
  layout->addLayout(presetRow);

  m_summary = new QLabel;
  m_summary->setWordWrap(true);
  m_summary->setObjectName("robotProblems");
  layout->addWidget(m_summary);
  layout->addWidget(designGroup());

  QFormLayout* form = nullptr;
  // Body.
  layout->addWidget(formGroup(tr("Body"), &form));
  m_name = new QLineEdit;
  m_name->setObjectName("name");
  connect(m_name, &QLineEdit::textEdited, this, [this](const QString& text) {
    m_document->edit(
        tr("Rename robot"), [&](RobotSpec& s) { s.name = text.toStdString(); }, "name");
  });
  m_refreshers.push_back([this] { m_name->setText(QString::fromStdString(m_document->spec().name)); });
  addRow(form, tr("Name"), "name", {m_name}, {}, tr("Shown in titles and run folders"));
  addSizeRow(form, tr("Size"), "body.size", [](RobotSpec& s) -> Vec3& { return s.body.size; });
  addMassRow(form, "body.mass", [](RobotSpec& s) -> double& { return s.body.mass; });

  // Legs.
  layout->addWidget(formGroup(tr("Legs"), &form));
  m_legCount = new QSpinBox;
  m_legCount->setObjectName("legs.count");
  m_legCount->setRange(2, 2 * kMaxPairs);
  m_legCount->setSingleStep(2);
  leaveUndoKeysToTheDocument(m_legCount);
  connect(m_legCount, &QSpinBox::valueChanged, this, [this](int count) {
    m_document->edit(
        tr("Change leg count"),
        [count](RobotSpec& s) {
          s.legs.count = count;
          // Keep one hip position per pair: spread the pairs evenly along the body.
          if (count % 2 == 0 && static_cast<int>(s.legs.attachX.size()) != count / 2)
            s.legs.attachX = spreadPairs(count / 2, s.body.size[0]);
          dropRangesOfMissingDimensions(s);
        },
        "legs.count");
  });
  m_refreshers.push_back([this] { m_legCount->setValue(m_document->spec().legs.count); });
  addRow(form, tr("Count"), "legs.count", {m_legCount}, {}, tr("Even, 2 to 8 (pairs front to back)"));
  std::vector<QWidget*> attach;
  for (int p = 0; p < kMaxPairs; ++p) {
    auto* spin = doubleEditor(
        QString("legs.attach_x[%1]").arg(p), tr("Hip x of pair %1").arg(p),
        [p](RobotSpec& s) -> double& {
          if (static_cast<int>(s.legs.attachX.size()) <= p)
            s.legs.attachX.resize(static_cast<std::size_t>(p) + 1, 0.0);
          return s.legs.attachX[static_cast<std::size_t>(p)];
        },
        -5.0, 5.0, 3, 0.005);
    m_attachX.push_back(spin);
    attach.push_back(spin);
  }
  addRow(form, tr("Hip x"), "legs.attach_x", attach, "m",
         tr("Hip position of each pair along the body (front first), within the body's length"));
  // The pairs' boxes go in a grid of their own (laid out by refresh, as the pairs change).
  m_attachGrid = new QGridLayout;
  m_attachGrid->setSpacing(4);
  m_attachGrid->setContentsMargins(0, 0, 0, 0);
  for (QDoubleSpinBox* spin : m_attachX) m_rows.back().values->removeWidget(spin);
  m_rows.back().values->insertLayout(0, m_attachGrid, 1);
  addRow(form, tr("Hip height"), "legs.attach_y",
         {doubleEditor(
             "legs.attach_y", tr("Hip height"), [](RobotSpec& s) -> double& { return s.legs.attachY; }, -5.0,
             5.0, 3, 0.005)},
         "m", tr("Hip height relative to the body centre, within the body's height"));

  // Segments.
  layout->addWidget(formGroup(tr("Segments"), &form));
  addSizeRow(form, tr("Thigh"), "legs.thigh.size", [](RobotSpec& s) -> Vec3& { return s.legs.thigh.size; });
  addMassRow(form, "legs.thigh.mass", [](RobotSpec& s) -> double& { return s.legs.thigh.mass; });
  addSizeRow(form, tr("Shin"), "legs.shin.size", [](RobotSpec& s) -> Vec3& { return s.legs.shin.size; });
  addMassRow(form, "legs.shin.mass", [](RobotSpec& s) -> double& { return s.legs.shin.mass; });
  m_pawMode = new QComboBox;
  m_pawMode->setObjectName("legs.paw_mode");
  addChoice(m_pawMode, tr("parallel (3 joints)"),
            tr("Parallel: 3 joints, the paw held parallel to the ground"));
  addChoice(m_pawMode, tr("none (2 joints)"), tr("None: 2 joints, the shin's end is the foot"));
  connect(m_pawMode, &QComboBox::currentIndexChanged, this, [this](int i) {
    m_document->edit(tr("Change paw mode"), [i](RobotSpec& s) {
      s.legs.pawMode = i == 0 ? PawMode::Parallel : PawMode::None;
      dropRangesOfMissingDimensions(s);
    });
  });
  m_refreshers.push_back(
      [this] { m_pawMode->setCurrentIndex(m_document->spec().legs.pawMode == PawMode::Parallel ? 0 : 1); });
  addRow(form, tr("Paw"), "legs.paw_mode", {m_pawMode}, {}, {});
  const std::size_t before = m_rows.size();
  addSizeRow(form, tr("Paw size"), "legs.paw.size", [](RobotSpec& s) -> Vec3& { return s.legs.paw.size; });
  addMassRow(form, "legs.paw.mass", [](RobotSpec& s) -> double& { return s.legs.paw.mass; });

  // Joints.
  layout->addWidget(formGroup(tr("Joints (0° = leg straight down)"), &form));
  addLimitsRow(form, tr("Hip"), "legs.hip.limits_deg",
               [](RobotSpec& s) -> std::array<double, 2>& { return s.legs.hip.limitsDeg; });
  addLimitsRow(form, tr("Knee"), "legs.knee.limits_deg",
               [](RobotSpec& s) -> std::array<double, 2>& { return s.legs.knee.limitsDeg; });
  addLimitsRow(form, tr("Ankle"), "legs.ankle.limits_deg",
               [](RobotSpec& s) -> std::array<double, 2>& { return s.legs.ankle.limitsDeg; });
  for (std::size_t r = before; r < before + 2; ++r)
    for (QWidget* w : m_rows[r].editors) m_pawEditors.push_back(w);
  for (QWidget* w : m_rows.back().editors) m_pawEditors.push_back(w);

  // Motors and materials.
  layout->addWidget(formGroup(tr("Motors"), &form));
  addRow(form, tr("Max torque"), "motors.max_torque",
         {doubleEditor(
             "motors.max_torque", tr("Max torque"),
             [](RobotSpec& s) -> double& { return s.motors.maxTorque; }, 0.0, 100000.0, 3, 0.5)},
         "N·m", tr("The angular motor's maximum force, within [0.001, 100000]"));
  addRow(form, tr("Max speed"), "motors.max_speed",
         {doubleEditor(
             "motors.max_speed", tr("Max speed"), [](RobotSpec& s) -> double& { return s.motors.maxSpeed; },
             0.0, 1000.0, 3, 0.5)},
         "rad/s", tr("The fastest a joint may be driven, within [0.001, 1000]"));
  layout->addWidget(formGroup(tr("Materials"), &form));
  addRow(form, tr("Friction μ"), "materials.friction",
         {doubleEditor(
             "materials.friction", tr("Friction"),
             [](RobotSpec& s) -> double& { return s.materials.friction; }, 0.0, 10.0, 2, 0.05)},
         {}, tr("Coulomb friction between robot and ground, within [0, 10]"));
  layout->addStretch(1);
  addRangeControls();
  // A number box asks for room for its widest value (100000.000 N·m); the form's values are
  // short, and a size row holds three boxes and ↔: they may shrink so that the column fits the
  // dock at 1280 × 800 (a longer value scrolls in its box; a wider dock widens them).
  for (QAbstractSpinBox* spin : content->findChildren<QAbstractSpinBox*>())
    spin->setMinimumWidth(std::min(spin->minimumSizeHint().width(), kNarrowNumberWidth));
  placeInScrollArea(this, content, 10);

  connect(m_document, &RobotDocument::changed, this, &RobotPanel::refresh);
  refresh();
}

// Quantities that must be > 0 still take 0 in their box: the robot's check then names the
// problem at the field (a box that refused 0 would silently put the old value back).
QDoubleSpinBox* RobotPanel::doubleEditor(const QString& key, const QString& label, DoubleRef ref, double lo,
                                         double hi, int decimals, double step) {
  auto* spin = new QDoubleSpinBox;
  spin->setObjectName(key);
  spin->setRange(lo, hi);
  spin->setDecimals(decimals);
  spin->setSingleStep(step);
  spin->setAccelerated(true);
  leaveUndoKeysToTheDocument(spin);
  connect(spin, &QDoubleSpinBox::valueChanged, this, [this, ref, key, label](double v) {
    m_document->edit(
        tr("Change %1").arg(label.toLower()), [&](RobotSpec& s) { ref(s) = v; }, key);
  });
  m_refreshers.push_back([this, spin, ref] {
    RobotSpec copy = m_document->spec();
    spin->setValue(ref(copy));
  });
  return spin;
}

void RobotPanel::addRow(QFormLayout* form, const QString& label, const QString& path,
                        std::vector<QWidget*> editors, const QString& unit, const QString& tip) {
  auto* field = new QWidget;
  auto* lines = new QVBoxLayout(field);
  lines->setContentsMargins(0, 0, 0, 0);
  lines->setSpacing(2);
  auto* h = new QHBoxLayout;
  h->setSpacing(4);
  lines->addLayout(h);
  for (QWidget* e : editors) {
    if (!tip.isEmpty() && e->toolTip().isEmpty()) e->setToolTip(tip);
    h->addWidget(e, 1);
  }
  QLabel* unitLabel = nullptr;
  if (!unit.isEmpty()) {
    unitLabel = new QLabel(unit);
    unitLabel->setMinimumWidth(34);
    h->addWidget(unitLabel);
  }
  form->addRow(label, field);
  Row row;
  row.path = path;
  row.editors = std::move(editors);
  row.values = h;
  row.lines = lines;
  row.unit = unit;
  row.unitLabel = unitLabel;
  row.error = new QLabel;
  row.error->setObjectName("error:" + path);
  row.error->setWordWrap(true);
  row.error->setStyleSheet("color: #b00020;");
  row.error->hide();
  form->addRow(row.error);
  m_rows.push_back(std::move(row));
}

void RobotPanel::addSizeRow(QFormLayout* form, const QString& label, const QString& path,
                            std::function<Vec3&(RobotSpec&)> ref) {
  std::vector<QWidget*> editors;
  const char* axes[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    auto* spin = doubleEditor(
        QString("%1[%2]").arg(path).arg(i), label + " " + axes[i],
        [ref, i](RobotSpec& s) -> double& { return ref(s)[i]; }, 0.0, 10.0, 3, 0.005);
    spin->setToolTip(
        tr("Full extent along %1 (x forward, y up, z lateral), within [0.001, 10]").arg(axes[i]));
    editors.push_back(spin);
  }
  addRow(form, label, path, editors, "m", {});
}

void RobotPanel::addMassRow(QFormLayout* form, const QString& path, std::function<double&(RobotSpec&)> ref) {
  addRow(form, tr("Mass"), path, {doubleEditor(path, path, std::move(ref), 0.0, 10000.0, 3, 0.05)}, "kg",
         tr("Within [0.001, 10000]"));
}

void RobotPanel::addLimitsRow(QFormLayout* form, const QString& label, const QString& path,
                              std::function<std::array<double, 2>&(RobotSpec&)> ref) {
  std::vector<QWidget*> editors;
  for (std::size_t i = 0; i < 2; ++i) {
    auto* spin = doubleEditor(
        QString("%1[%2]").arg(path).arg(i), label + (i == 0 ? " minimum" : " maximum"),
        [ref, i](RobotSpec& s) -> double& { return ref(s)[i]; }, -180.0, 180.0, 1, 5.0);
    spin->setPrefix(i == 0 ? tr("min ") : tr("max "));
    spin->setToolTip(tr("Within [-180, 180]°; min <= max, and the range includes 0"));
    editors.push_back(spin);
  }
  addRow(form, label, path, editors, "°", {});
}

void RobotPanel::refresh() {
  {
    // Put the spec's values into the editors without making new edits.
    std::vector<std::unique_ptr<QSignalBlocker>> blockers;
    for (const Row& row : m_rows)
      for (QWidget* w : row.editors) blockers.push_back(std::make_unique<QSignalBlocker>(w));
    for (const auto& put : m_refreshers) put();
  }
  const RobotSpec& spec = m_document->spec();
  layOutHipBoxes();
  for (QWidget* w : m_pawEditors) w->setEnabled(spec.legs.pawMode == PawMode::Parallel);
  refreshRanges();
  followDocument();
  showProblems();
}

// One line for one or two pairs; more go two to a line, front pairs first, so that a box keeps
// room for a value such as -0.200 in a dock of 330 pixels (four on a line had widened the whole
// form past the dock, its units and ↔ buttons out of sight).
void RobotPanel::layOutHipBoxes() {
  const RobotSpec& spec = m_document->spec();
  const int pairs = std::min(spec.legs.count / 2, static_cast<int>(spec.legs.attachX.size()));
  const int perLine = std::min(std::max(pairs, 1), 2);
  for (QDoubleSpinBox* spin : m_attachX) m_attachGrid->removeWidget(spin);
  for (int p = 0; p < kMaxPairs; ++p) {
    QDoubleSpinBox* spin = m_attachX[static_cast<std::size_t>(p)];
    const bool used = p < pairs;
    if (used) m_attachGrid->addWidget(spin, p / perLine, p % perLine);
    spin->setVisible(used);
  }
}

void RobotPanel::followDocument() {
  const std::string text = robotToJsonText(m_document->spec());
  int shown = -1;
  for (std::size_t i = 0; i < m_presetTexts.size(); ++i)
    if (m_presetTexts[i].second == text) shown = m_presets->findText(m_presetTexts[i].first);
  m_presets->setCurrentIndex(shown);
}

void RobotPanel::showProblems() {
  const bool wasValid = m_problems.empty();
  m_problems = m_document->problems();
  std::vector<ProblemPlace> places;
  for (const SpecProblem& p : m_problems) places.push_back(placeOf(p));
  QStringList unplaced;
  for (Row& row : m_rows) {
    QStringList messages;
    bool valueProblem = false;
    for (const ProblemPlace& p : places)
      if (!p.rowPath.isEmpty() && pathMatches(p.rowPath, row.path)) {
        messages << p.message;
        valueProblem = valueProblem || p.dimension.empty();
      }
    row.error->setText(messages.join("\n"));
    row.error->setVisible(!messages.isEmpty());
    for (QWidget* w : row.editors)
      w->setStyleSheet(valueProblem ? QStringLiteral("background: #fde7ea;") : QString());
  }
  // A range's problem marks its min and max, not the value.
  for (const RangeControl& c : m_ranges) {
    const bool marked =
        std::ranges::any_of(places, [&](const ProblemPlace& p) { return p.dimension == c.dimension; });
    for (QWidget* w : {c.min, c.max})
      w->setStyleSheet(marked ? QStringLiteral("background: #fde7ea;") : QString());
  }
  for (const ProblemPlace& p : places) {
    bool placed = false;
    for (const Row& row : m_rows)
      placed = placed || (!p.rowPath.isEmpty() && pathMatches(p.rowPath, row.path));
    if (!placed) unplaced << (p.rowPath.isEmpty() ? p.message : p.rowPath + ": " + p.message);
  }
  if (m_problems.empty()) {
    m_summary->setText(tr("<span style='color:#2e7d32'>✔ The robot is valid.</span>"));
  } else {
    QString text =
        tr("<span style='color:#b00020'>✖ %n problem(s): fix the marked fields to start a run.</span>",
           nullptr, static_cast<int>(m_problems.size()));
    if (!unplaced.isEmpty()) text += "<br>" + unplaced.join("<br>").toHtmlEscaped();
    m_summary->setText(text);
  }
  if (wasValid != m_problems.empty()) emit validityChanged(m_problems.empty());
}

// The engine names a range's problem by its place in the list ("design.ranges[2]") or, for the
// rules across ranges, by "design" with the dimension first in the message; both go to the row
// of the dimension. Everything else is at its own field's row.
RobotPanel::ProblemPlace RobotPanel::placeOf(const SpecProblem& problem) const {
  const auto controlOf = [this](const std::string& dimension) -> const RangeControl* {
    for (const RangeControl& c : m_ranges)
      if (c.dimension == dimension) return &c;
    return nullptr;
  };
  const QString listed = QStringLiteral("design.ranges[");
  const auto& ranges = m_document->spec().design.ranges;
  if (problem.path.startsWith(listed)) {
    const int i = problem.path.mid(listed.size()).section(']', 0, 0).toInt();
    if (i >= 0 && i < static_cast<int>(ranges.size()))
      if (const RangeControl* c = controlOf(ranges[static_cast<std::size_t>(i)].dimension)) {
        const QString key = QString::fromStdString(c->dimension);
        return {c->rowPath, c->dimension,
                problem.message.contains(key) ? problem.message : key + ": " + problem.message};
      }
    return {QStringLiteral("design"), {}, problem.message};
  }
  if (problem.path == QLatin1String("design"))
    for (const RangeControl& c : m_ranges)
      if (problem.message.startsWith(QString::fromStdString(c.dimension) + ' '))
        return {c.rowPath, c.dimension, problem.message};
  return {problem.path, {}, problem.message};
}

QWidget* RobotPanel::designGroup() {
  auto* box = formGroup(tr("Design ranges (co-design)"), &m_designForm);
  box->setObjectName("designGroup");
  m_designSummary = new QLabel;
  m_designSummary->setObjectName("designSummary");
  m_designSummary->setWordWrap(true);
  m_designForm->addRow(m_designSummary);
  m_masses = new QComboBox;
  m_masses->setObjectName("design.masses");
  addChoice(m_masses, tr("density"),
            tr("Density: each part keeps the nominal part's mass per unit volume, so a longer thigh "
               "is heavier"));
  addChoice(m_masses, tr("fixed"),
            tr("Fixed: each part keeps the mass written here, whatever its size (the motors and "
               "what the body carries weigh the same)"));
  connect(m_masses, &QComboBox::currentIndexChanged, this, [this](int i) {
    m_document->edit(tr("Change design masses"), [i](RobotSpec& s) {
      s.design.masses = i == 0 ? DesignMasses::Density : DesignMasses::Fixed;
    });
  });
  addRow(m_designForm, tr("Masses"), "design", {m_masses}, {},
         tr("How the masses follow a design's sizes: density (each part keeps its mass per unit "
            "volume) or fixed (each part keeps its mass). Hips that are not ranges keep their "
            "place as a fraction of the body."));
  return box;
}

void RobotPanel::addRangeControls() {
  // Every dimension the engine can design on any robot the form can make: four pairs, a paw.
  RobotSpec widest = m_document->spec();
  widest.legs.count = 2 * kMaxPairs;
  widest.legs.attachX.resize(kMaxPairs, 0.0);
  widest.legs.pawMode = PawMode::Parallel;
  for (const DesignDimension& d : designDimensions(widest)) {
    // The key's value box: "legs.thigh.size.y" is the box "legs.thigh.size[1]".
    QString name = QString::fromStdString(d.key);
    QString what = tr("range");
    for (const auto& [axis, index] : {std::pair{".x", 0}, std::pair{".y", 1}, std::pair{".z", 2}})
      if (name.contains(".size") && name.endsWith(axis)) {
        name = name.chopped(2) + QStringLiteral("[%1]").arg(index);
        what = tr("%1 range").arg(QLatin1String(axis + 1));
      }
    if (name.startsWith("legs.attach_x[")) what = tr("pair %1 range").arg(name.section('[', 1).chopped(1));
    for (Row& row : m_rows)
      for (QWidget* editor : row.editors)
        if (editor->objectName() == name)
          if (auto* spin = qobject_cast<QDoubleSpinBox*>(editor)) addRangeControl(row, spin, d.key, what);
  }
  for (Row& row : m_rows) addRangeButton(row);
}

// A dimension in words, for undo texts and tool tips ("thigh length (along the leg)").
QString RobotPanel::meaningOf(const std::string& dimension) const {
  for (const DesignDimension& d : designDimensions(m_document->spec()))
    if (d.key == dimension) return QString::fromStdString(d.meaning);
  return QString::fromStdString(dimension);  // a part the robot no longer has
}

void RobotPanel::addRangeControl(Row& row, QDoubleSpinBox* value, const std::string& dimension,
                                 const QString& what) {
  const QString key = QString::fromStdString(dimension);
  const QString named = tr("%1 (%2)").arg(meaningOf(dimension), key);
  RangeControl c;
  c.dimension = dimension;
  c.rowPath = row.path;
  c.value = value;
  c.toggle = new QAction(what, this);
  c.toggle->setObjectName("range:" + key);
  c.toggle->setCheckable(true);
  c.toggle->setToolTip(
      tr("Make %1 a range [min, max] that evolution searches with the gait (one design gene); off: the "
         "value as written")
          .arg(named));
  c.line = new QWidget;
  auto* h = new QHBoxLayout(c.line);
  h->setContentsMargins(0, 0, 0, 0);
  h->setSpacing(4);
  auto* label = new QLabel(what);
  label->setStyleSheet("color: #555;");
  h->addWidget(label);
  for (int end = 0; end < 2; ++end) {
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(QStringLiteral("range:%1:%2").arg(key, end == 0 ? "min" : "max"));
    spin->setRange(value->minimum(), value->maximum());
    spin->setDecimals(value->decimals());
    spin->setSingleStep(value->singleStep());
    spin->setAccelerated(true);
    spin->setToolTip(tr("The %1 of %2 evolution may choose; the value above must lie in the range")
                         .arg(end == 0 ? tr("least") : tr("most"), named));
    leaveUndoKeysToTheDocument(spin);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, dimension, end](double v) {
      m_document->edit(
          tr("Change the range of %1").arg(meaningOf(dimension)),
          [&](RobotSpec& s) {
            const int i = rangeIndex(s, dimension);
            if (i >= 0) s.design.ranges[static_cast<std::size_t>(i)].range[static_cast<std::size_t>(end)] = v;
          },
          QStringLiteral("range:%1:%2").arg(QString::fromStdString(dimension)).arg(end));
    });
    if (end == 1) h->addWidget(new QLabel(QStringLiteral("–")));
    h->addWidget(spin, 1);
    (end == 0 ? c.min : c.max) = spin;
  }
  if (!row.unit.isEmpty()) h->addWidget(new QLabel(row.unit));
  row.lines->addWidget(c.line);
  c.line->hide();
  connect(c.toggle, &QAction::toggled, this, [this, dimension](bool on) {
    const QString title = meaningOf(dimension);
    m_document->edit(on ? tr("Make %1 a range").arg(title) : tr("Fix %1 at its value").arg(title),
                     [&](RobotSpec& s) { setRange(s, dimension, on); });
  });
  m_ranges.push_back(c);
}

// One ↔ per row, after the unit (a row of three boxes has no room for three): it switches the
// row's one dimension, or opens a menu of the row's dimensions (x, y, z; each pair).
void RobotPanel::addRangeButton(Row& row) {
  std::vector<QAction*> actions;
  for (const RangeControl& c : m_ranges)
    if (c.rowPath == row.path) actions.push_back(c.toggle);
  if (actions.empty()) return;
  auto* button = new QToolButton;
  button->setObjectName("rangeButton:" + row.path);
  if (actions.size() == 1) {
    button->setDefaultAction(actions.front());
  } else {
    auto* menu = new QMenu(button);
    for (QAction* a : actions) menu->addAction(a);
    button->setMenu(menu);
    button->setPopupMode(QToolButton::InstantPopup);
    button->setCheckable(true);
    button->setToolTip(
        tr("Make some of these dimensions ranges [min, max] that evolution searches with "
           "the gait (a design gene each)"));
  }
  button->setText(QStringLiteral("↔"));
  button->setMaximumWidth(22);
  // No menu arrow: ↔ means the same on every row, and the room goes to the numbers.
  button->setStyleSheet(QStringLiteral("QToolButton::menu-indicator { image: none; width: 0; }"));
  if (row.unitLabel) row.unitLabel->setMinimumWidth(0);  // the unit and ↔ take the unit's room
  row.values->addWidget(button);
  row.rangeButton = button;
}

void RobotPanel::refreshRanges() {
  const RobotSpec& spec = m_document->spec();
  const std::vector<DesignDimension> dims = designDimensions(spec);
  for (const RangeControl& c : m_ranges) {
    const QSignalBlocker blockToggle(c.toggle), blockMin(c.min), blockMax(c.max);
    const int i = rangeIndex(spec, c.dimension);
    const bool exists =
        std::ranges::any_of(dims, [&](const DesignDimension& d) { return d.key == c.dimension; });
    c.toggle->setChecked(i >= 0);
    c.toggle->setEnabled(exists);
    c.toggle->setVisible(!c.value->isHidden());  // an unused pair's hip goes with its box
    c.line->setVisible(i >= 0);
    if (i >= 0) {
      const DesignRange& r = spec.design.ranges[static_cast<std::size_t>(i)];
      c.min->setValue(r.range[0]);
      c.max->setValue(r.range[1]);
    }
  }
  // A row's ↔ is down while one of its dimensions is a range, and off when none can be one.
  for (const Row& row : m_rows) {
    if (!row.rangeButton) continue;
    bool any = false, on = false;
    for (const RangeControl& c : m_ranges)
      if (c.rowPath == row.path) any = any || c.toggle->isEnabled(), on = on || c.toggle->isChecked();
    row.rangeButton->setEnabled(any);
    if (row.rangeButton->isCheckable()) row.rangeButton->setChecked(on);
  }
  const QSignalBlocker blockMasses(m_masses);
  m_masses->setCurrentIndex(spec.design.masses == DesignMasses::Density ? 0 : 1);
  m_designForm->setRowVisible(m_masses->parentWidget(), hasDesign(spec));
  if (!hasDesign(spec)) {
    m_designSummary->setText(
        tr("A fixed robot: no design genes. The ↔ button beside a dimension makes it a range "
           "[min, max] that evolution searches together with the gait."));
    return;
  }
  QStringList names;
  for (const DesignRange& r : orderedDesignRanges(spec))
    for (const DesignDimension& d : dims)
      if (d.key == r.dimension) names << QString::fromStdString(d.meaning);
  const int genes = static_cast<int>(spec.design.ranges.size());
  const QString listed = names.join(", ").toHtmlEscaped();
  m_designSummary->setText(
      genes == 1
          ? tr("<b>1 design gene</b>: %1 (evolution searches it with the gait).").arg(listed)
          : tr("<b>%1 design genes</b>: %2 (evolution searches them with the gait).").arg(genes).arg(listed));
}

QString RobotPanel::designSummary() const { return m_designSummary->text(); }

QString RobotPanel::errorAt(const QString& path) const {
  for (const Row& row : m_rows)
    if (row.path == path) return row.error->text();
  return {};
}

}  // namespace leggen::ui
