# Every open trial (latched): the people being approached, in ~frame_id.
Header header
proxemics_msgs/Proposal[] proposals
