// What the Robot and Evolution panels share: titled groups of form rows, and the scrolling
// column that holds them in a dock.
#pragma once

#include <QString>
#include <Qt>

class QComboBox;
class QFormLayout;
class QGroupBox;
class QWidget;

namespace leggen::ui {

/// A titled group box with a form layout (returned in `form`) whose fields grow to its width.
QGroupBox* formGroup(const QString& title, QFormLayout** form);

/// Makes `content` the scrolling column of `panel`: vertical scrolling only, no frame, filling
/// the panel. Its combo boxes may shrink to `comboLength` characters (their full texts are in
/// their lists), so the column fits a narrow dock.
void placeInScrollArea(QWidget* panel, QWidget* content, int comboLength);

/// Where addChoice keeps a choice's description (its list line's tooltip, unless it says why the
/// choice is disabled).
constexpr int kChoiceDescriptionRole = Qt::UserRole + 1;
/// Adds a choice to `box`, shown by its short `name` (whole, in a narrow dock); its `description`
/// is the tooltip of its line in the list.
void addChoice(QComboBox* box, const QString& name, const QString& description);

}  // namespace leggen::ui
