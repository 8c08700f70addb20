# How one candidate motion primitive scored (DA-BSP, Algorithm 1), averaged over simulated observations.
string name
float64 J                       # expected cost
float64 control_cost            # c_u
float64 goal_cost               # c_G (0 without a goal)
float64 uncertainty_cost        # c_Sigma: trace of the worst-case (or collapsed) covariance
float64 ambiguity_cost          # c_w = 1 / (KL_A + eps), KL_A over the association space
float64 expected_kl_u           # E[KL_u of the posterior weights]
float64 expected_modes          # E[number of posterior components]
float64 eta_da                  # E[weight of the component holding the sampled true pose]
float64 truth_lost              # P(that weight < 0.01): the true pose's mode pruned, a wrong association
string[] continuation           # horizon > 1: the primitives after this one in its best sequence
float64 pruned_mass             # E[weight the simulated updates dropped (the hypothesis budget, pruning), over the sequence]
float64 pruning_bound           # how much that could have moved J (2 x pruned_mass x the largest step cost)
float64 collision_risk          # weight of the modes in which it leaves the free space, driven from their means
bool blocked                    # it does so in the heaviest mode or in more than max_collision_risk: never best
bool bounded                    # branch and bound stopped scoring it once it could not beat the best: J is a lower bound; never best
geometry_msgs/Pose2D[] steps           # the primitive: body-frame increments (x [m], y [m], theta [rad]), for executives
geometry_msgs/Pose2D[] predicted_path  # the heaviest component's mean after each step
