# The people_msgs/Person layout that people trackers publish (wg-perception/people), field for
# field, so that the generated type has the same MD5 sum and a tracker's messages arrive as is.
string              name
geometry_msgs/Point position
geometry_msgs/Point velocity
float64             reliability
string[]            tagnames
string[]            tags
