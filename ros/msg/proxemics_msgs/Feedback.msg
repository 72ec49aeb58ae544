# One person's answer to one approach (docs/ros.md, "Approaching a person"): `trial` is the trial
# number the ~approach service returned (and proposals carries). Feedback for another trial, for
# a trial already answered, or for a person without a trial is refused and changes nothing.
uint8 REWARD = 0            # value: the paper's reward R (any finite number)
uint8 ACCEPTABLE = 1        # value: 1 = the approach was acceptable, 0 = it was not
uint8 REACTED_DISTANCE = 2  # value: metres from the person at which they reacted (>= 0)
string id                   # the person's id: people_msgs/Person name
uint64 trial                # the trial this answers
uint8 kind
float64 value
