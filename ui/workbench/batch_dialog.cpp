#include "workbench/batch_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QThread>
#include <QTimer>

#include <functional>

#include "leggen/common/error.h"
#include "leggen/run/run_estimate.h"
#include "leggen/run/seed_list.h"
#include "workbench/run_status_bar.h"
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

// A word of a command line, quoted for a POSIX shell when it needs to be.
QString shellWord(const QString& word) {
  static const QRegularExpression plain(QStringLiteral("^[A-Za-z0-9_./=:,+-]+$"));
  if (plain.match(word).hasMatch()) return word;
  return "'" + QString(word).replace("'", "'\\''") + "'";
}

// "1 run", "4 runs".
QString counted(std::size_t n, const QString& one, const QString& many) {
  return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? one : many);
}

}  // namespace

BatchDialog::BatchDialog(const QString& setsFolder, const QString& runsFolder, int workers, QWidget* parent)
    : QDialog(parent), m_runsFolder(runsFolder) {
  setWindowTitle(tr("Run batch"));
  setObjectName("batchDialog");
  m_set = new QLineEdit(this);
  m_set->setObjectName("batchSetFile");
  m_set->setPlaceholderText(tr("an experiment-set file (.json)"));
  m_folder = new QLineEdit(this);
  m_folder->setObjectName("batchFolder");
  m_folder->setPlaceholderText(tr("a new folder, or a batch folder to continue"));
  m_seeds = new QLineEdit(this);
  m_seeds->setObjectName("batchSeeds");
  m_seeds->setPlaceholderText(tr("the file's"));
  m_seeds->setToolTip(tr("Empty: the file's seeds. 10: seeds 1 to 10. 3, 7, 11-15: these seeds."));
  m_overrides = new QPlainTextEdit(this);
  m_overrides->setObjectName("batchOverrides");
  m_overrides->setPlaceholderText(tr("one per line, e.g. walk.time=10 (for every experiment)"));
  m_overrides->setToolTip(
      tr("Parameter overrides, section.key=value, as --set on the command line; "
         "applied after the file's shared ones and before each experiment's own"));
  m_overrides->setTabChangesFocus(true);
  m_overrides->setFixedHeight(m_overrides->fontMetrics().lineSpacing() * 4 + 10);
  m_workers = new QSpinBox(this);
  m_workers->setObjectName("batchWorkers");
  m_workers->setRange(1, 1024);
  m_workers->setValue(std::max(1, workers));
  m_workers->setToolTip(tr("Walk worker processes (results do not depend on it)"));
  auto label = [this](const char* name) {
    auto* l = new QLabel(this);
    l->setObjectName(name);
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
  };
  m_plan = label("batchPlan");
  m_note = label("batchNote");
  m_command = label("batchCommand");
  m_command->setStyleSheet("color: palette(dark)");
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
  form->addRow(tr("Seeds"), m_seeds);
  form->addRow(tr("Overrides"), m_overrides);
  form->addRow(tr("Workers"), m_workers);
  form->addRow(m_plan);
  form->addRow(m_note);
  form->addRow(m_command);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  m_ok = buttons->button(QDialogButtonBox::Ok);
  m_ok->setText(tr("Start"));
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &BatchDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  // The plan (robots loaded, walks measured) follows a pause in the typing; Start checks again.
  m_pause = new QTimer(this);
  m_pause->setSingleShot(true);
  m_pause->setInterval(300);
  connect(m_pause, &QTimer::timeout, this, &BatchDialog::check);
  auto typed = [this] { m_pause->start(); };
  connect(m_set, &QLineEdit::textChanged, this, typed);
  connect(m_folder, &QLineEdit::textChanged, this, typed);
  connect(m_seeds, &QLineEdit::textChanged, this, typed);
  connect(m_overrides, &QPlainTextEdit::textChanged, this, typed);
  connect(m_workers, &QSpinBox::valueChanged, this, typed);
  resize(620, sizeHint().height());
  check();
}

QString BatchDialog::setFile() const { return QDir::fromNativeSeparators(m_set->text().trimmed()); }

QString BatchDialog::folder() const {
  const QString typed = QDir::fromNativeSeparators(m_folder->text().trimmed());
  if (typed.isEmpty()) return {};
  // A bare name goes where runs go.
  return QDir::cleanPath(QDir(m_runsFolder).absoluteFilePath(typed));
}

std::vector<std::uint64_t> BatchDialog::seeds() const {
  const std::string text = m_seeds->text().trimmed().toStdString();
  if (text.empty()) return {};
  try {
    return parseSeedList(text);
  } catch (const InputError&) {
    return {};
  }
}

std::vector<std::string> BatchDialog::overrides() const {
  std::vector<std::string> out;
  for (const QString& line : m_overrides->toPlainText().split('\n'))
    if (const QString a = line.trimmed(); !a.isEmpty()) out.push_back(a.toStdString());
  return out;
}

int BatchDialog::workers() const { return m_workers->value(); }
QString BatchDialog::note() const { return m_note->text(); }
QString BatchDialog::plan() const { return m_plan->text(); }
QString BatchDialog::commandLine() const { return m_command->text(); }

void BatchDialog::accept() {
  checkNow();  // what was typed a moment ago counts
  if (m_ok->isEnabled()) QDialog::accept();
}

void BatchDialog::checkNow() {
  m_pause->stop();
  check();
}

QString BatchDialog::folderNote(QString* problem) const {
  const QString dir = folder();
  const QFileInfo info(dir);
  if (dir.isEmpty())
    *problem = tr("Type or choose the batch folder.");
  else if (!info.exists())
    return tr("A new batch folder: %1").arg(dir);
  else if (!info.isDir())
    *problem = tr("%1 is a file, not a folder.").arg(dir);
  else if (RunsPanel::isBatchFolder(dir))
    return tr("Continues the batch in %1 (its finished runs are kept).").arg(dir);
  else if (!QDir(dir).isEmpty())
    *problem = tr("%1 holds files but no batch: choose a new or empty folder, or a batch folder.").arg(dir);
  else
    return tr("An empty folder: the batch is written into %1").arg(dir);
  return {};
}

void BatchDialog::check() {
  QString problem, what, plan;
  const QString set = setFile();
  if (set.isEmpty())
    problem = tr("Choose the experiment-set file.");
  else if (!QFileInfo(set).isFile())
    problem = tr("There is no file %1.").arg(set);
  else
    what = folderNote(&problem);
  QString command;
  if (problem.isEmpty()) {
    try {
      ExperimentSet experiments = loadExperimentSet(set.toStdString());
      const QString seedText = m_seeds->text().trimmed();
      const std::vector<std::uint64_t> chosen =
          seedText.isEmpty() ? std::vector<std::uint64_t>{} : parseSeedList(seedText.toStdString());
      adjustExperimentSet(experiments, chosen, overrides());
      const std::vector<BatchRun> runs = planBatch(experiments, folder().toStdString(), {});
      const BatchEstimate estimate = estimateBatch(runs, [this](const WalkSetup& setup) {
        const QString key =
            QString::fromStdString(setup.robotSource + '\n' + toString(setup.method) + '\n' +
                                   toString(setup.pattern) + '\n' + paramsToJsonText(setup.params));
        if (!m_walkSeconds.contains(key)) m_walkSeconds[key] = measureWalkCpuSeconds(setup);
        return m_walkSeconds[key];
      });
      const double seconds =
          estimate.cpuSeconds / std::max(1, std::min(workers(), QThread::idealThreadCount()));
      plan = tr("%1 × %2 = %3: at most %L4 walks, about %5 on %6.")
                 .arg(counted(experiments.experiments.size(), tr("experiment"), tr("experiments")),
                      counted(experiments.seeds.size(), tr("seed"), tr("seeds")),
                      counted(runs.size(), tr("run"), tr("runs")))
                 .arg(estimate.walks)
                 .arg(RunStatusBar::formatEstimate(seconds), counted(workers(), tr("worker"), tr("workers")));
      for (const std::string& p : estimate.problems)
        plan += "<br><span style='color:#b00020'>" +
                tr("Cannot start: %1").arg(QString::fromStdString(p)).toHtmlEscaped() + "</span>";
      if (estimate.runs == 0) problem = tr("No run of this batch can start.");
      QStringList words{"leggen-cli", "batch", set, "--out", folder()};
      if (!seedText.isEmpty()) words << "--seeds" << QString::fromStdString(seedListText(chosen));
      for (const std::string& a : overrides()) words << "--set" << QString::fromStdString(a);
      words << "--workers" << QString::number(workers());
      for (QString& w : words) w = shellWord(w);
      command = words.join(' ');
    } catch (const InputError& e) {
      problem = QString::fromStdString(e.what());
    }
  }
  m_plan->setText(plan);
  m_plan->setVisible(!plan.isEmpty());
  m_note->setText(problem.isEmpty() ? what : problem);
  m_command->setText(command);
  m_command->setVisible(!command.isEmpty());
  m_ok->setEnabled(problem.isEmpty());
}

}  // namespace leggen::ui
