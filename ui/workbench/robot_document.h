// The robot being edited (one mutator). RobotDocument owns the RobotSpec and its
// QUndoStack: every change is an undo command through edit(); forms and views only read spec()
// and listen to changed().
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>

#include <functional>
#include <vector>

#include "leggen/robot/robot_spec.h"

namespace leggen::ui {

/// One problem of the spec, located by its field path ("legs.hip.limits_deg").
struct SpecProblem {
  QString path;     ///< field path as in the robot file; empty if it names no field
  QString message;  ///< what is wrong
};

class RobotDocument : public QObject {
  Q_OBJECT

 public:
  explicit RobotDocument(QObject* parent = nullptr);
  Q_DISABLE_COPY_MOVE(RobotDocument)

  const RobotSpec& spec() const { return m_spec; }
  QUndoStack* undoStack() { return &m_undo; }
  /// File the robot was loaded from or saved to (empty: never saved).
  QString filePath() const { return m_filePath; }
  bool isModified() const { return !m_undo.isClean(); }
  /// The name shown in titles: the robot's name, and the file name if any.
  QString displayName() const;

  /// Applies `change` to a copy of the spec as one undoable command named `text`. Consecutive
  /// edits with the same non-empty `mergeKey` (one field being typed into) merge into one.
  void edit(const QString& text, const std::function<void(RobotSpec&)>& change, const QString& mergeKey = {});
  /// Replaces the whole spec (a preset) as one undoable command.
  void replaceSpec(const RobotSpec& spec, const QString& text);
  /// Loads a robot file. On failure returns false, sets `error` (file, field, problem) and
  /// leaves the document exactly as it was.
  bool load(const QString& path, QString* error);
  /// Replaces the spec without undo history (a fresh document), e.g. the start-up robot.
  void reset(const RobotSpec& spec, const QString& filePath);
  /// Saves through a temporary file and a rename; on success the document is clean.
  bool save(const QString& path, QString* error);

  /// Every problem of the spec (field rules and cross-field rules), empty when it is valid.
  std::vector<SpecProblem> problems() const;

  // Used by the undo command.
  void setSpecFromCommand(const RobotSpec& spec);

 signals:
  void changed();
  void modifiedChanged(bool modified);
  void filePathChanged(const QString& path);

 private:
  RobotSpec m_spec;
  QUndoStack m_undo;
  QString m_filePath;
};

}  // namespace leggen::ui
