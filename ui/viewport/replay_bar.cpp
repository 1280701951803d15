#include "viewport/replay_bar.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <vector>

#include "viewport/camera.h"
#include "viewport/elided_label.h"
#include "viewport/flow_layout.h"
#include "viewport/replay_player.h"

namespace leggen::ui {
namespace {

constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0};
constexpr int kTimelineSteps = 1000;  // slider resolution (per walk)

QToolButton* button(const QString& text, const QIcon& icon, const QString& tip, QWidget* parent) {
  auto* b = new QToolButton(parent);
  b->setText(text);
  if (!icon.isNull()) b->setIcon(icon);
  b->setToolTip(tip);
  b->setAutoRaise(true);
  return b;
}

}  // namespace

ReplayBar::ReplayBar(ReplayPlayer* player, QWidget* parent) : QWidget(parent), m_player(player) {
  setObjectName("replayBar");
  // Its width follows the viewport's, never the other way round (its controls wrap instead);
  // its height follows from its width.
  QSizePolicy policy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  policy.setHeightForWidth(true);
  setSizePolicy(policy);
  const QStyle* s = style();
  // The title on a row of its own, cut with "…" at the bar's width: a title that changes length
  // must not move the controls (a click would land in the wrong one).
  m_title = new ElidedLabel(this);
  m_title->setObjectName("replayTitle");
  m_play = button(tr("Play"), s->standardIcon(QStyle::SP_MediaPlay), tr("Play / pause (Space)"), this);
  m_play->setObjectName("replayPlay");
  // (Space is the window's: a shortcut of this button worked only while it was on screen and
  // nothing else had the key.)
  m_back = button(tr("Back"), s->standardIcon(QStyle::SP_MediaSeekBackward), tr("One frame back"), this);
  m_forward = button(tr("Step"), s->standardIcon(QStyle::SP_MediaSeekForward), tr("One frame forward"), this);
  m_speed = new QComboBox(this);
  m_speed->setObjectName("replaySpeed");
  for (double v : kSpeeds) m_speed->addItem(QStringLiteral("%1×").arg(v), v);
  m_speed->setCurrentIndex(3);
  m_speed->setToolTip(tr("Replay speed"));
  m_timeline = new QSlider(Qt::Horizontal, this);
  m_timeline->setObjectName("replayTimeline");
  m_timeline->setRange(0, kTimelineSteps);
  m_timeline->setToolTip(tr("Drag to scrub through the walk"));
  m_loop = new QCheckBox(tr("Loop"), this);
  m_followRobot = new QCheckBox(tr("Follow robot"), this);
  m_followRobot->setChecked(true);
  m_trails = new QCheckBox(tr("Trails"), this);
  m_trails->setChecked(true);
  m_contacts = new QCheckBox(tr("Contacts"), this);
  m_contacts->setChecked(true);
  m_followChampion = new QCheckBox(tr("Follow the champion"), this);
  m_followChampion->setObjectName("followChampion");
  m_followChampion->setToolTip(tr("During a run, replay each new best as it is found"));
  m_followChampion->setChecked(true);
  auto* champion = button(tr("Champion"), {}, tr("Replay the run's champion"), this);
  champion->setToolButtonStyle(Qt::ToolButtonTextOnly);
  m_generation = new QSpinBox(this);
  m_generation->setPrefix(tr("gen "));
  m_index = new QSpinBox(this);
  m_index->setPrefix(tr("# "));
  m_walk = button(tr("Walk"), {}, tr("Replay this individual of the run"), this);
  m_walk->setToolButtonStyle(Qt::ToolButtonTextOnly);
  auto* design = button(tr("Design"), {}, tr("Back to the robot being designed, at rest"), this);
  design->setToolButtonStyle(Qt::ToolButtonTextOnly);
  m_readout = new QLabel(this);
  m_readout->setObjectName("replayReadout");
  m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);

  // Rows: the title; transport and timeline; the readout (two lines: the figures so far, and at
  // the end how the walk ended); then the choices of what to replay and how to view it, in groups
  // that wrap onto as many rows as the width needs (FlowLayout), so that every control is on
  // screen at any width and the bar never widens the window.
  m_readout->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  m_readout->setMinimumWidth(0);
  m_readout->setWordWrap(true);
  m_readout->setFixedHeight(2 * m_readout->fontMetrics().lineSpacing() + 2);
  m_timeline->setMinimumWidth(80);
  m_timeline->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  auto* transport = new QHBoxLayout;
  transport->setSpacing(2);
  for (QWidget* w : std::initializer_list<QWidget*>{m_back, m_play, m_forward, m_speed, m_timeline, m_loop})
    transport->addWidget(w);
  auto* choices = new QWidget(this);
  choices->setObjectName("replayChoices");
  QSizePolicy flowPolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  flowPolicy.setHeightForWidth(true);
  choices->setSizePolicy(flowPolicy);
  auto* flow = new FlowLayout(choices, 10);
  // A group of controls that stays on one row.
  auto group = [choices, flow](std::initializer_list<QWidget*> widgets) {
    auto* g = new QWidget(choices);
    auto* row = new QHBoxLayout(g);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(2);
    for (QWidget* w : widgets) row->addWidget(w);
    flow->addWidget(g);
  };
  group({champion, m_generation, m_index, m_walk});
  group({design, m_followChampion});
  const struct {
    const char* name;
    int preset;
  } views[] = {{"Side", static_cast<int>(OrbitCamera::Preset::Side)},
               {"Top", static_cast<int>(OrbitCamera::Preset::Top)},
               {"¾", static_cast<int>(OrbitCamera::Preset::ThreeQuarter)},
               {"Reset", -1}};
  std::vector<QWidget*> cameras;
  for (const auto& v : views) {
    auto* b = button(tr(v.name), {}, tr("Camera: %1 view").arg(tr(v.name)), this);
    b->setObjectName(QStringLiteral("camera%1").arg(v.preset));
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    connect(b, &QToolButton::clicked, this, [this, p = v.preset] { emit presetRequested(p); });
    cameras.push_back(b);
  }
  group({cameras[0], cameras[1], cameras[2], cameras[3]});
  group({m_followRobot, m_trails, m_contacts});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 4);
  layout->setSpacing(2);
  layout->addWidget(m_title);
  layout->addLayout(transport);
  layout->addWidget(m_readout);
  layout->addWidget(choices);

  connect(m_play, &QToolButton::clicked, m_player, &ReplayPlayer::togglePlaying);
  connect(m_back, &QToolButton::clicked, m_player, &ReplayPlayer::stepBack);
  connect(m_forward, &QToolButton::clicked, m_player, &ReplayPlayer::stepForward);
  connect(m_speed, &QComboBox::currentIndexChanged, this,
          [this](int i) { m_player->setSpeed(m_speed->itemData(i).toDouble()); });
  connect(m_loop, &QCheckBox::toggled, m_player, &ReplayPlayer::setLoop);
  connect(m_timeline, &QSlider::valueChanged, this, [this](int v) {
    if (m_player->recording()) m_player->seek(m_player->recording()->duration() * v / kTimelineSteps);
  });
  connect(champion, &QToolButton::clicked, this, &ReplayBar::championRequested);
  connect(m_walk, &QToolButton::clicked, this,
          [this] { emit individualRequested(m_generation->value(), m_index->value()); });
  connect(design, &QToolButton::clicked, this, &ReplayBar::designRequested);
  // The timeline follows every frame; the play button only a change of state (setting its icon
  // each frame loaded the icon and re-laid out the bar 15 times a second).
  connect(m_player, &ReplayPlayer::frameChanged, this, &ReplayBar::syncTimeline);
  connect(m_player, &ReplayPlayer::playingChanged, this, &ReplayBar::syncToPlayer);
  setGenerations(-1, 0);
  setReplayEnabled(false);
}

void ReplayBar::setReplayEnabled(bool on) {
  for (QWidget* w : std::initializer_list<QWidget*>{m_play, m_back, m_forward, m_speed, m_timeline, m_loop})
    w->setEnabled(on);
}

void ReplayBar::setTitle(const QString& text) {
  m_title->setText(text);
  m_readout->setToolTip(text);
}

void ReplayBar::setReadout(const QString& text) { m_readout->setText(text); }

void ReplayBar::setGenerations(int last, int populationSize) {
  const bool any = last >= 0;
  m_generation->setRange(0, std::max(0, last));
  m_index->setRange(0, std::max(0, populationSize - 1));
  for (QWidget* w : std::initializer_list<QWidget*>{m_generation, m_index, m_walk}) w->setEnabled(any);
}

void ReplayBar::showChosen(int generation, int index) {
  if (generation < 0 || index < 0) return;
  // The range first: a walk of the run can be newer than the range last set.
  m_generation->setMaximum(std::max(m_generation->maximum(), generation));
  m_index->setMaximum(std::max(m_index->maximum(), index));
  m_generation->setValue(generation);
  m_index->setValue(index);
}

void ReplayBar::syncToPlayer() {
  const QStyle* s = style();
  m_play->setIcon(s->standardIcon(m_player->playing() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  m_play->setText(m_player->playing() ? tr("Pause") : tr("Play"));
  syncTimeline();
}

void ReplayBar::syncTimeline() {
  if (const auto& rec = m_player->recording(); rec && rec->duration() > 0) {
    const QSignalBlocker block(m_timeline);
    m_timeline->setValue(static_cast<int>(std::lround(m_player->time() / rec->duration() * kTimelineSteps)));
  }
}

}  // namespace leggen::ui
