#include "workbench/batch_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include <functional>

#include "workbench/runs_panel.h"

namespace leggen::ui {
namespace {

// A line edit with a Browse… button beside it that fills it with `pick()`'s answer.
QWidget* withBrowse(QLineEdit* edit, const std::function<QString()>& pick, QWidget* parent) {
  auto* row = new QWidget(parent);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(edit, 1);
  auto* browse = new QPushButton(QObject::tr("Browse…"), row);
  layout->addWidget(browse);
  QObject::connect(browse, &QPushButton::clicked, edit, [edit, pick] {
    if (const QString chosen = pick(); !chosen.isEmpty()) edit->setText(QDir::toNativeSeparators(chosen));
  });
  return row;
}

}  // namespace

BatchDialog::BatchDialog(const QString& setsFolder, const QString& runsFolder, QWidget* parent)
    : QDialog(parent), m_runsFolder(runsFolder) {
  setWindowTitle(tr("Run batch"));
  setObjectName("batchDialog");
  m_set = new QLineEdit(this);
  m_set->setObjectName("batchSetFile");
  m_set->setPlaceholderText(tr("an experiment-set file (.json)"));
  m_folder = new QLineEdit(this);
  m_folder->setObjectName("batchFolder");
  m_folder->setPlaceholderText(tr("a new folder, or a batch folder to continue"));
  m_note = new QLabel(this);
  m_note->setObjectName("batchNote");
  m_note->setWordWrap(true);
  auto* form = new QFormLayout(this);
  form->addRow(tr("Experiment set"), withBrowse(
                                         m_set,
                                         [this, setsFolder] {
                                           return QFileDialog::getOpenFileName(
                                               this, tr("Experiment set"), setsFolder,
                                               tr("Experiment sets (*.json)"));
                                         },
                                         this));
  form->addRow(tr("Batch folder"), withBrowse(
                                       m_folder,
                                       [this] {
                                         return QFileDialog::getExistingDirectory(
                                             this, tr("Batch folder to continue"), m_runsFolder);
                                       },
                                       this));
  form->addRow(m_note);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  m_ok = buttons->button(QDialogButtonBox::Ok);
  m_ok->setText(tr("Start"));
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(m_set, &QLineEdit::textChanged, this, &BatchDialog::check);
  connect(m_folder, &QLineEdit::textChanged, this, &BatchDialog::check);
  resize(560, sizeHint().height());
  check();
}

QString BatchDialog::setFile() const { return QDir::fromNativeSeparators(m_set->text().trimmed()); }

QString BatchDialog::folder() const {
  const QString typed = QDir::fromNativeSeparators(m_folder->text().trimmed());
  if (typed.isEmpty()) return {};
  // A bare name goes where runs go.
  return QDir::cleanPath(QDir(m_runsFolder).absoluteFilePath(typed));
}

QString BatchDialog::note() const { return m_note->text(); }

void BatchDialog::check() {
  QString problem, what;
  const QString set = setFile(), dir = folder();
  const QFileInfo folderInfo(dir);
  if (set.isEmpty())
    problem = tr("Choose the experiment-set file.");
  else if (!QFileInfo(set).isFile())
    problem = tr("There is no file %1.").arg(set);
  else if (dir.isEmpty())
    problem = tr("Type or choose the batch folder.");
  else if (!folderInfo.exists())
    what = tr("A new batch folder: %1").arg(dir);
  else if (!folderInfo.isDir())
    problem = tr("%1 is a file, not a folder.").arg(dir);
  else if (RunsPanel::isBatchFolder(dir))
    what = tr("Continues the batch in %1 (its finished runs are kept).").arg(dir);
  else if (!QDir(dir).isEmpty())
    problem = tr("%1 holds files but no batch: choose a new or empty folder, or a batch folder.").arg(dir);
  else
    what = tr("An empty folder: the batch is written into %1").arg(dir);
  m_note->setText(problem.isEmpty() ? what : problem);
  m_ok->setEnabled(problem.isEmpty());
}

}  // namespace leggen::ui
