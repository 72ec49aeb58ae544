# The approach to one person in a trial (docs/ros.md, "Approaching a person"). Fixed for the
# trial: id, trial, the means. Re-evaluated as the person and the robot move: the rest.
# Relationship degree r_i (Eq. 7): 0 = familiar, 1 = stranger; the means are those of the
# fuzzy sets Fam, Acq, Str (the paper's initial estimate 0, 0.5, 1).
string id                      # the person's id: people_msgs/Person name
uint64 trial                   # the trial number: Feedback.trial answers it
float64 mean_familiar          # μ_Fam
float64 mean_acquaintance      # μ_Acq
float64 mean_stranger          # μ_Str
float64 sigma_si               # σ_si, metres (Eq. 5-9 with these means, at the robot's distance)
float64 robot_distance         # metres from the robot to the person when this was evaluated
float64 approach_distance      # metres from the person along the approach ray, on B_p
float64 interaction_distance   # metres from the person along the approach ray, on B_i
float64 approach_angle         # radians between the person's facing and the approach ray
geometry_msgs/PoseStamped left   # the goal on the ray at +approach_angle, facing the person
geometry_msgs/PoseStamped right  # the goal on the ray at -approach_angle, facing the person
