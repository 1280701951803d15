#include "workbench/form_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QFrame>
#include <QGroupBox>
#include <QScrollArea>
#include <QVBoxLayout>

namespace leggen::ui {

QGroupBox* formGroup(const QString& title, QFormLayout** form) {
  auto* box = new QGroupBox(title);
  *form = new QFormLayout(box);
  (*form)->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  (*form)->setContentsMargins(8, 6, 8, 6);
  (*form)->setVerticalSpacing(4);
  return box;
}

void placeInScrollArea(QWidget* panel, QWidget* content, int comboLength) {
  for (QComboBox* box : content->findChildren<QComboBox*>()) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(comboLength);
  }
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* outer = new QVBoxLayout(panel);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);
}

void addChoice(QComboBox* box, const QString& name, const QString& description) {
  box->addItem(name);
  box->setItemData(box->count() - 1, description, Qt::ToolTipRole);
  box->setItemData(box->count() - 1, description, kChoiceDescriptionRole);
}

}  // namespace leggen::ui
