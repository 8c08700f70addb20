// An RViz panel for the da_bsp_planner node: the mixture as weight bars, the localization state,
// buttons that call the node's services, and the last plan as a table.
#pragma once

#include <ros/ros.h>
#include <rviz/panel.h>

#include <atomic>
#include <string>

#include "da_bsp_planner/GmmBelief.h"
#include "da_bsp_planner/PlanAction.h"
#include "da_bsp_planner/PlanResult.h"
#include "std_msgs/String.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace da_bsp_planner {

class BeliefPanel : public rviz::Panel {
  Q_OBJECT
 public:
  explicit BeliefPanel(QWidget* parent = nullptr);
  void onInitialize() override;
  void load(const rviz::Config& config) override;
  void save(rviz::Config config) const override;

 private Q_SLOTS:
  void subscribe();  // to the node named in the namespace field
  void plan();
  void globalLocalization();
  void executeBest();

 private:
  void onBelief(const GmmBelief::ConstPtr& msg);
  void onState(const std_msgs::String::ConstPtr& msg);
  void onPlan(const PlanResult::ConstPtr& msg);  // the last plan, whoever asked (the executive too)
  // Service calls block for a plan's or a step's duration: each runs on its own thread and reports
  // back on the GUI thread; one at a time.
  template <typename Call>
  void callInBackground(const QString& what, Call call);
  std::string resolve(const std::string& name) const;

  ros::NodeHandle nh_;
  ros::Subscriber belief_sub_, state_sub_, plan_sub_;
  std::string ns_;
  std::atomic<bool> busy_{false};
  QLineEdit* ns_edit_ = nullptr;
  QLabel* state_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* belief_table_ = nullptr;
  QTableWidget* plan_table_ = nullptr;
  QPushButton* plan_button_ = nullptr;
  QPushButton* global_button_ = nullptr;
  QPushButton* execute_button_ = nullptr;
};

}  // namespace da_bsp_planner
