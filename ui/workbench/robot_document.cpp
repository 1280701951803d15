#include "workbench/robot_document.h"

#include <QFileInfo>
#include <QUndoCommand>

#include "leggen/common/error.h"
#include "leggen/robot/robot_model.h"

namespace leggen::ui {
namespace {

constexpr const char* kCheckSource = "robot";

bool sameSpec(const RobotSpec& a, const RobotSpec& b) { return robotToJsonText(a) == robotToJsonText(b); }

class SpecCommand : public QUndoCommand {
 public:
  SpecCommand(RobotDocument* doc, RobotSpec before, RobotSpec after, const QString& text, QString mergeKey)
      : QUndoCommand(text),
        m_doc(doc),
        m_before(std::move(before)),
        m_after(std::move(after)),
        m_mergeKey(std::move(mergeKey)) {}
  void undo() override { m_doc->setSpecFromCommand(m_before); }
  void redo() override { m_doc->setSpecFromCommand(m_after); }
  int id() const override { return m_mergeKey.isEmpty() ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const SpecCommand*>(other);
    if (o->m_mergeKey != m_mergeKey) return false;
    m_after = o->m_after;
    if (sameSpec(m_before, m_after)) setObsolete(true);
    return true;
  }

 private:
  RobotDocument* m_doc;
  RobotSpec m_before, m_after;
  QString m_mergeKey;
};

}  // namespace

RobotDocument::RobotDocument(QObject* parent) : QObject(parent) {
  connect(&m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

QString RobotDocument::displayName() const {
  const QString name = QString::fromStdString(m_spec.name);
  return m_filePath.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(name, QFileInfo(m_filePath).fileName());
}

void RobotDocument::edit(const QString& text, const std::function<void(RobotSpec&)>& change,
                         const QString& mergeKey) {
  RobotSpec after = m_spec;
  change(after);
  if (sameSpec(after, m_spec)) return;
  m_undo.push(new SpecCommand(this, m_spec, std::move(after), text, mergeKey));
}

void RobotDocument::replaceSpec(const RobotSpec& spec, const QString& text) {
  m_undo.push(new SpecCommand(this, m_spec, spec, text, {}));
}

void RobotDocument::setSpecFromCommand(const RobotSpec& spec) {
  m_spec = spec;
  emit changed();
}

void RobotDocument::reset(const RobotSpec& spec, const QString& filePath) {
  m_undo.clear();
  m_spec = spec;
  m_undo.setClean();
  m_filePath = filePath;
  emit filePathChanged(m_filePath);
  emit changed();
  emit modifiedChanged(false);
}

bool RobotDocument::load(const QString& path, QString* error) {
  try {
    // Read and validate completely before touching the document.
    RobotSpec spec = readRobotSpec(path.toStdString());
    buildRobotModel(spec, path.toStdString());
    reset(spec, path);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

bool RobotDocument::save(const QString& path, QString* error) {
  try {
    saveRobot(m_spec, path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  m_filePath = path;
  m_undo.setClean();
  emit filePathChanged(m_filePath);
  return true;
}

std::vector<SpecProblem> RobotDocument::problems() const {
  try {
    buildRobotModel(m_spec, kCheckSource);  // the file's field rules and the model's
    return {};
  } catch (const InputError& e) {
    std::vector<SpecProblem> out;
    for (const InputProblem& p : e.details())
      out.push_back({QString::fromStdString(p.field), QString::fromStdString(p.message)});
    return out;
  }
}

}  // namespace leggen::ui
