# The people_msgs/People layout (wg-perception/people): the tracked people of one frame.
Header header
people_msgs/Person[] people
