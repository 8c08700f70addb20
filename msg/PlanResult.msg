# Every successful plan_action's answer, published latched for viewers (the RViz BeliefPanel), whoever asked.
Header header           # stamp: when the plan was made; frame_id: the world frame
string best             # the primitive of least expected cost
PrimitiveScore[] scores
float64 planning_time   # [s]
