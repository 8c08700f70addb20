#include "belief_panel.h"

#include <std_srvs/Empty.h>
#include <std_srvs/Trigger.h>
#include <pluginlib/class_list_macros.hpp>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMetaObject>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <thread>

namespace da_bsp_planner {

namespace {

QTableWidget* makeTable(const QStringList& headers) {
  auto* t = new QTableWidget(0, headers.size());
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->setVisible(false);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionMode(QAbstractItemView::NoSelection);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->horizontalHeader()->setStretchLastSection(true);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  return t;
}

QTableWidgetItem* cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QString number(double v, int digits) {
  return std::isfinite(v) ? QString::number(v, 'f', digits) : QString("-");
}

// The larger standard deviation of the position block of a row-major 3x3 covariance.
double sigmaXy(const boost::array<double, 9>& c) {
  const double a = c[0], b = c[1], d = c[4];
  const double half_trace = 0.5 * (a + d), det = a * d - b * b;
  return std::sqrt(std::max(0.0, half_trace + std::sqrt(std::max(0.0, half_trace * half_trace - det))));
}

}  // namespace

BeliefPanel::BeliefPanel(QWidget* parent) : rviz::Panel(parent) {
  setMinimumWidth(480);  // the tables' columns without a scroll bar
  auto* layout = new QVBoxLayout;
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel("Node namespace:"));
  ns_edit_ = new QLineEdit;
  ns_edit_->setPlaceholderText("/ (the planner's topics and services live here)");
  top->addWidget(ns_edit_);
  layout->addLayout(top);

  state_ = new QLabel("state: (no message yet)");
  state_->setTextFormat(Qt::RichText);
  layout->addWidget(state_);

  belief_table_ = makeTable({"weight", "floor", "scene", "σxy [m]", "σyaw [rad]", "x, y, yaw"});
  layout->addWidget(belief_table_, 1);

  auto* buttons = new QHBoxLayout;
  plan_button_ = new QPushButton("Plan");
  plan_button_->setToolTip("plan_action over every configured primitive; the scores fill the table below");
  global_button_ = new QPushButton("Global localization");
  global_button_->setToolTip("global_localization: the next scan's global hypotheses become the belief");
  execute_button_ = new QPushButton("Execute best");
  execute_button_->setToolTip("execute_step of plan_and_execute (on_request:=true): plans and drives the best primitive");
  buttons->addWidget(plan_button_);
  buttons->addWidget(global_button_);
  buttons->addWidget(execute_button_);
  layout->addLayout(buttons);

  plan_table_ = makeTable({"primitive", "J", "control", "goal", "uncertainty", "ambiguity", "E[modes]", "eta_da"});
  layout->addWidget(plan_table_, 1);
  status_ = new QLabel;
  status_->setWordWrap(true);
  layout->addWidget(status_);
  setLayout(layout);

  connect(ns_edit_, &QLineEdit::editingFinished, this, &BeliefPanel::subscribe);
  connect(plan_button_, &QPushButton::clicked, this, &BeliefPanel::plan);
  connect(global_button_, &QPushButton::clicked, this, &BeliefPanel::globalLocalization);
  connect(execute_button_, &QPushButton::clicked, this, &BeliefPanel::executeBest);
}

void BeliefPanel::onInitialize() {
  subscribe();
  ROS_INFO("da_bsp_planner/BeliefPanel: loaded, listening on %s", resolve("belief").c_str());
}

void BeliefPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  QString ns;
  if (config.mapGetString("Namespace", &ns)) ns_edit_->setText(ns);
  subscribe();
}

void BeliefPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Namespace", ns_edit_->text());
}

std::string BeliefPanel::resolve(const std::string& name) const {
  return ros::names::resolve(ns_.empty() ? name : ros::names::append(ns_, name));
}

void BeliefPanel::subscribe() {
  const std::string ns = ns_edit_->text().trimmed().toStdString();
  if (ns == ns_ && belief_sub_) return;
  ns_ = ns;
  // rviz spins the global queue on the GUI thread: the callbacks may touch the widgets.
  belief_sub_ = nh_.subscribe(resolve("belief"), 1, &BeliefPanel::onBelief, this);
  state_sub_ = nh_.subscribe(resolve("localization_state"), 1, &BeliefPanel::onState, this);
  plan_sub_ = nh_.subscribe(resolve("plan_result"), 1, &BeliefPanel::onPlan, this);
  Q_EMIT configChanged();
}

void BeliefPanel::onBelief(const GmmBelief::ConstPtr& msg) {
  belief_table_->setRowCount(static_cast<int>(msg->components.size()));
  for (std::size_t k = 0; k < msg->components.size(); ++k) {
    const GaussianComponent& c = msg->components[k];
    const int row = static_cast<int>(k);
    auto* bar = new QProgressBar;
    bar->setRange(0, 1000);
    bar->setValue(static_cast<int>(std::lround(1000.0 * std::clamp(c.weight, 0.0, 1.0))));
    bar->setFormat(QString::number(c.weight, 'f', 3));
    bar->setTextVisible(true);
    belief_table_->setCellWidget(row, 0, bar);
    belief_table_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(c.floor_name)));
    belief_table_->setItem(row, 2, new QTableWidgetItem(c.scene >= 0 ? QString::fromStdString(c.scene_name) : QString("-")));
    belief_table_->setItem(row, 3, cell(number(sigmaXy(c.covariance), 3)));
    belief_table_->setItem(row, 4, cell(number(std::sqrt(std::max(0.0, c.covariance[8])), 3)));
    belief_table_->setItem(row, 5,
                           cell(QString("%1, %2, %3").arg(number(c.mean.x, 2), number(c.mean.y, 2), number(c.mean.theta, 2))));
  }
}

void BeliefPanel::onState(const std_msgs::String::ConstPtr& msg) {
  const QString s = QString::fromStdString(msg->data);
  const QString colour = s == "localized" ? "#2e9d3a" : s == "ambiguous" ? "#d08a00" : s == "lost" ? "#c62828" : "#777777";
  state_->setText(QString("state: <b><span style=\"color:%1\">%2</span></b>").arg(colour, s.toHtmlEscaped()));
}

template <typename Call>
void BeliefPanel::callInBackground(const QString& what, Call call) {
  if (busy_.exchange(true)) {
    status_->setText("busy: " + what + " waits for the last call to return");
    return;
  }
  status_->setText(what + " ...");
  std::thread([this, what, call]() {
    // call() returns a function to run on the GUI thread with the outcome.
    auto report = call();
    QMetaObject::invokeMethod(
        this,
        [this, report]() {
          report();
          busy_ = false;
        },
        Qt::QueuedConnection);
  }).detach();
}

void BeliefPanel::plan() {
  const std::string name = resolve("plan_action");
  callInBackground("plan_action", [this, name]() -> std::function<void()> {
    PlanAction srv;
    if (!ros::service::call(name, srv))
      return [this, name]() { status_->setText(QString::fromStdString("plan_action: no service at " + name)); };
    if (!srv.response.success)
      return [this, msg = srv.response.message]() { status_->setText(QString::fromStdString("plan_action refused: " + msg)); };
    // The table fills from plan_result, which the node publishes for every plan.
    return []() {};
  });
}

void BeliefPanel::onPlan(const PlanResult::ConstPtr& msg) {
  const PlanResult& res = *msg;
  plan_table_->setRowCount(static_cast<int>(res.scores.size()));
  for (std::size_t k = 0; k < res.scores.size(); ++k) {
    const PrimitiveScore& s = res.scores[k];
    const int row = static_cast<int>(k);
    // A sequence (horizon > 1) shows its continuation; a blocked primitive (it would leave the free
    // space in the heaviest mode) is greyed.
    QString label = QString::fromStdString(s.name);
    for (const std::string& next : s.continuation) label += QString::fromUtf8(" \u2192 ") + QString::fromStdString(next);
    if (s.blocked) label += " (blocked)";
    if (s.bounded) label += " (bounded)";
    auto* name = new QTableWidgetItem(label);
    if (s.blocked) name->setForeground(QColor(150, 150, 150));
    QFont font = name->font();
    font.setBold(s.name == res.best);
    name->setFont(font);
    plan_table_->setItem(row, 0, name);
    const double values[] = {s.J, s.control_cost, s.goal_cost, s.uncertainty_cost, s.ambiguity_cost, s.expected_modes, s.eta_da};
    for (int col = 0; col < 7; ++col) {
      QTableWidgetItem* item = cell(number(values[col], col == 3 ? 4 : 3));
      item->setFont(font);
      if (s.name == res.best) item->setBackground(QColor(200, 240, 200));
      plan_table_->setItem(row, col + 1, item);
    }
    if (s.name == res.best) name->setBackground(QColor(200, 240, 200));
  }
  status_->setText(QString("plan: best %1, %2 primitives in %3 s")
                       .arg(QString::fromStdString(res.best))
                       .arg(res.scores.size())
                       .arg(res.planning_time, 0, 'f', 3));
}

void BeliefPanel::globalLocalization() {
  const std::string name = resolve("global_localization");
  callInBackground("global_localization", [this, name]() -> std::function<void()> {
    std_srvs::Empty srv;
    const bool ok = ros::service::call(name, srv);
    return [this, ok, name]() {
      status_->setText(QString::fromStdString(ok ? "global_localization: the next scan's hypotheses become the belief"
                                                 : "global_localization: no service at " + name));
    };
  });
}

void BeliefPanel::executeBest() {
  const std::string name = resolve("execute_step");
  callInBackground("execute_step", [this, name]() -> std::function<void()> {
    std_srvs::Trigger srv;
    if (!ros::service::call(name, srv))
      return [this, name]() {
        status_->setText(
            QString::fromStdString("execute_step: no service at " + name + " (run plan_and_execute with on_request:=true)"));
      };
    return [this, ok = srv.response.success, msg = srv.response.message]() {
      status_->setText(QString::fromStdString(std::string(ok ? "executed: " : "execute_step failed: ") + msg));
    };
  });
}

}  // namespace da_bsp_planner

PLUGINLIB_EXPORT_CLASS(da_bsp_planner::BeliefPanel, rviz::Panel)
