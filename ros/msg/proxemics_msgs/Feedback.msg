# One person's feedback on the robot's current proposal (docs/ros.md, "Feedback").
uint8 REWARD = 0            # value: the paper's reward R (any finite number)
uint8 ACCEPTABLE = 1        # value: 1 = the approach was acceptable, 0 = it was not
uint8 REACTED_DISTANCE = 2  # value: metres from the person at which they reacted (> 0)
string id                   # the person's id: people_msgs/Person name
uint8 kind
float64 value
