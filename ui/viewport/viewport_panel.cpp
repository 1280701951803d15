#include "viewport/viewport_panel.h"

#include <QCheckBox>
#include <QLabel>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "leggen/common/error.h"
#include "leggen/robot/robot_model.h"
#include "viewport/design_ghosts.h"
#include "viewport/readout.h"
#include "viewport/replay_bar.h"
#include "viewport/viewport_widget.h"

namespace leggen::ui {

namespace {
constexpr int kReplayNice = 10;  // the replay thread's nice value (the window's walk workers: 5)
}  // namespace

ViewportPanel::ViewportPanel(QWidget* parent, bool allowOpenGl) : QWidget(parent) {
  m_replayThread.setMaxThreadCount(1);
  setObjectName("viewportPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  const QString problem =
      allowOpenGl ? ViewportWidget::openGlProblem() : QStringLiteral("The 3D viewport is switched off.");
  if (problem.isEmpty()) {
    m_viewport = new ViewportWidget(this);
    layout->addWidget(m_viewport, 1);
  } else {
    m_message = new QLabel(problem, this);
    m_message->setObjectName("viewportMessage");
    m_message->setAlignment(Qt::AlignCenter);
    m_message->setWordWrap(true);
    m_message->setMinimumSize(240, 200);
    m_message->setStyleSheet(
        "QLabel#viewportMessage { background: #1d2a38; color: #c9d6e3; padding: 16px; }");
    layout->addWidget(m_message, 1);
  }
  m_bar = new ReplayBar(&m_player, this);
  layout->addWidget(m_bar);

  connect(&m_player, &ReplayPlayer::frameChanged, this, &ViewportPanel::showFrame);
  connect(&m_player, &ReplayPlayer::playingChanged, this, [this](bool playing) {
    if (!playing) showFrame();  // the readout of the frame it stopped at
  });
  connect(&m_watcher, &QFutureWatcher<std::shared_ptr<ReplayRecording>>::finished, this,
          &ViewportPanel::replayWalked);
  connect(m_bar, &ReplayBar::championRequested, this, &ViewportPanel::championRequested);
  connect(m_bar, &ReplayBar::individualRequested, this, &ViewportPanel::individualRequested);
  connect(m_bar, &ReplayBar::designRequested, this, [this] {
    showDesignScene();
    setDesignHud();
  });
  if (m_viewport) {
    connect(m_bar, &ReplayBar::presetRequested, this, [this](int preset) {
      if (preset < 0)
        m_viewport->resetView();
      else
        m_viewport->setPreset(static_cast<OrbitCamera::Preset>(preset));
    });
    connect(m_bar->followRobotBox(), &QCheckBox::toggled, this, [this](bool on) {
      if (m_replaying) m_viewport->setFollow(on);
    });
    connect(m_bar->trailsBox(), &QCheckBox::toggled, m_viewport, &ViewportWidget::setShowTrails);
    connect(m_bar->contactsBox(), &QCheckBox::toggled, m_viewport, &ViewportWidget::setShowContacts);
  }
}

ViewportPanel::~ViewportPanel() {
  m_next.reset();
  m_watcher.waitForFinished();
}

QString ViewportPanel::message() const { return m_message ? m_message->text() : QString(); }

bool ViewportPanel::followChampion() const { return m_bar->followChampionBox()->isChecked(); }

void ViewportPanel::showDesign(const RobotSpec& spec) {
  QString note;
  try {
    const RobotModel model = buildRobotModel(spec, "the robot being designed");
    m_designParts = robotParts(model);
    m_designSummary = QStringLiteral("%1 at rest: %2 legs · body %3 × %4 × %5 m · leg %6 m · %7 kg")
                          .arg(QString::fromStdString(model.name()))
                          .arg(model.legCount())
                          .arg(spec.body.size[0], 0, 'f', 3)
                          .arg(spec.body.size[1], 0, 'f', 3)
                          .arg(spec.body.size[2], 0, 'f', 3)
                          .arg(model.legLength(), 0, 'f', 3)
                          .arg(model.totalMass(), 0, 'f', 2);
    if (m_designTerrain) m_designSummary += tr(" · on %1").arg(QString::fromStdString(m_designWorld.name));
    m_designFrame = restFrame(model, m_designWorld);
    m_designGhosts = ui::designGhosts(spec, m_designWorld);
    m_designSpan = m_designGhosts.empty()
                       ? QString()
                       : tr("design ranges: the ghosts are its smallest and largest designs");
    m_designSpec = spec;
  } catch (const InputError&) {
    note = tr("(the robot has problems: showing the last valid shape)");
  }
  showDesignScene();
  m_bar->setTitle(tr("Design preview"));
  setDesignHud();
  if (!note.isEmpty()) m_bar->setReadout(note);
}

void ViewportPanel::setDesignWorld(const WorldSpec& world) {
  m_designWorld = world;
  m_designTerrain = isFlat(world) ? nullptr : std::make_shared<const Terrain>(world);
  if (m_designSpec)
    showDesign(*m_designSpec);
  else
    showDesignScene();
}

void ViewportPanel::showDesignScene() {
  // The player first: stopping it shows its last frame once more (playingChanged), which must
  // come before the rest pose, not over it.
  m_player.setRecording(nullptr);
  m_replaying = false;
  m_bar->setReplayEnabled(false);
  if (!m_viewport) return;
  const bool first = m_viewport->view().frame->parts.empty();
  m_viewport->setRobot(m_designParts);
  m_viewport->setTerrain(m_designTerrain);
  m_viewport->setFrame(m_designFrame);
  m_viewport->setGhosts(m_designGhosts);
  m_viewport->setTrails({});
  m_viewport->setShowDistance(false);
  m_viewport->setFollow(false);
  if (first) m_viewport->resetView();
}

void ViewportPanel::setDesignHud() {
  const QString hover = m_viewport ? tr("hover a part for its name and size") : QString();
  m_bar->setReadout(m_designSpan.isEmpty() ? m_designSummary : m_designSummary + " · " + m_designSpan);
  m_bar->setTitle(tr("Design preview"));
  QStringList hud{m_designSummary};
  if (!m_designSpan.isEmpty()) hud << m_designSpan;
  if (m_viewport) m_viewport->setHud(hud << hover);
}

void ViewportPanel::startReplay(ReplayRequest request) {
  m_next = std::move(request);
  if (!m_watcher.isRunning()) launchNext();
  m_bar->setTitle(tr("Walking %1…").arg(QString::fromStdString(m_next ? m_next->label : m_running->label)));
}

void ViewportPanel::launchNext() {
  if (!m_next) return;
  m_running = std::move(*m_next);
  m_next.reset();
  // The re-walk runs on a thread of its own (about 0.3 s for a 60 s walk); the GUI keeps drawing.
  // That thread is niced below the walk workers (the window starts them at nice 5): during a
  // run it takes less CPU from them ("follow the champion" re-walks every new best), and it gets
  // more at a generation's end, when a core waits for the last walks. (SCHED_IDLE, tried, made
  // it wait indefinitely on a machine busy with anything else.)
  const ReplayRequest request = *m_running;
  m_watcher.setFuture(QtConcurrent::run(&m_replayThread, [request]() -> std::shared_ptr<ReplayRecording> {
    ::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), kReplayNice);
    try {
      return std::make_shared<ReplayRecording>(recordReplay(request));
    } catch (const std::exception& e) {
      auto failed = std::make_shared<ReplayRecording>();
      failed->result.reason = e.what();
      return failed;
    }
  }));
}

void ViewportPanel::waitForReplay() {
  // On what was asked, not on the thread: a short walk can be done before this is called, its
  // result still to be shown.
  while (m_running || m_next) {
    if (!m_running) launchNext();
    m_watcher.waitForFinished();
    replayWalked();
  }
}

void ViewportPanel::replayWalked() {
  // Already handled (waitForReplay), or the signal of a walk a newer request replaced: the
  // newer one's own signal follows.
  if (!m_running || !m_watcher.future().isFinished()) return;
  const std::shared_ptr<ReplayRecording> rec = m_watcher.result();
  ReplayRequest request = std::move(*m_running);
  m_running.reset();
  if (m_next) {  // a newer request is waiting: this one is stale
    launchNext();
    return;
  }
  if (rec->frames.empty()) {
    m_lastError = QString::fromStdString(rec->result.reason);
    m_bar->setTitle(tr("Cannot replay: %1").arg(m_lastError));
    emit replayFailed(m_lastError);
    return;
  }
  m_shown = std::move(request);
  m_replaying = true;
  m_bar->setReplayEnabled(true);
  m_bar->setTitle(tr("Replay: %1").arg(QString::fromStdString(m_shown->label)));
  m_bar->showChosen(m_shown->generation, m_shown->index);
  if (m_viewport) {
    m_viewport->setRobot(rec->parts);
    m_viewport->setGhosts({});  // a walk is one design
    // A walk on a world is shown on its terrain.
    m_viewport->setTerrain(
        isFlat(m_shown->setup.world) ? nullptr : std::make_shared<const Terrain>(m_shown->setup.world));
    m_viewport->setShowDistance(true);
    m_viewport->setFollow(m_bar->followRobotBox()->isChecked());
  }
  m_player.setRecording(rec);
  m_player.play();
  emit replayStarted(QString::fromStdString(m_shown->label));
}

void ViewportPanel::showFrame() {
  const auto& rec = m_player.recording();
  if (!rec || rec->frames.empty()) return;
  const std::size_t index = m_player.frameIndex();
  const QStringList lines = readoutLines(*rec, index);
  // While playing, the bar's readout changes at most every kReadoutIntervalMs: faster is not
  // readable, and each change re-lays out the bar. The viewport's own readout shows every frame.
  if (!m_player.playing() || !m_readoutClock.isValid() || m_readoutClock.elapsed() >= kReadoutIntervalMs ||
      index + 1 == rec->frames.size()) {
    m_bar->setReadout(readoutText(lines));
    m_readoutClock.start();
  }
  if (!m_viewport) return;
  m_viewport->setFrame(rec->frames[index]);
  if (m_viewport->showTrails()) m_viewport->setTrails(rec->trailsBefore(index, 3.0));
  QStringList hud = lines;
  if (m_shown) hud.prepend(QString::fromStdString(m_shown->label));
  m_viewport->setHud(hud);
}

void ViewportPanel::setWalksRunning(bool running) {
  m_player.setFrameInterval(!m_viewport                          ? kReadoutIntervalMs
                            : !running                           ? kIdleFrameIntervalMs
                            : ViewportWidget::softwareRenderer() ? kBusySoftwareFrameIntervalMs
                                                                 : kBusyFrameIntervalMs);
}

}  // namespace leggen::ui
