# The robot's belief: a Gaussian mixture over its pose, one component per data-association hypothesis.
Header header                  # frame_id: the world frame
GaussianComponent[] components # weights sum to 1
float64 kl_u                   # KL of the weights from uniform over the components (0 for one)
int32 modes
