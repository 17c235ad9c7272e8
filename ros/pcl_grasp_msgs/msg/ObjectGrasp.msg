# One object of a frame: what it is, where it is and how to take it (pcl_grasp::SceneObjectResult,
# or the single object of a pre-segmented cloud). Positions in metres, in the array's header frame.

# Its number in the frame, from 0, largest object first.
int32 id
# "bottle", "plate", "mug" or "unknown" (rejected); empty when the object could not be classified
# (error says why).
string object_class
bool rejected
# The classifier's one-vs-rest margins, parallel arrays in the bundle's class order.
string[] labels
float64[] margins
# Parallel to labels; empty unless the bundle was trained with probabilities.
float64[] probabilities

# The grasp, when has_grasp: position = the gripping point; orientation's x axis = approach (from
# the palm towards the object), y axis = closing (the fingers' line), z = approach x closing.
bool has_grasp
geometry_msgs/Pose grasp_pose
# Opening needed at the gripping point, m.
float32 width
# The strategy's confidence in [0, 1].
float32 score
string strategy
# False when the strategy knows the grasp cannot work (too wide, meets the table or another object).
bool feasible
# Fallbacks taken and problems found, one sentence each.
string[] warnings

# The mean of its points, and the box around them: box_pose is the box's centre and axes (z the
# table's normal in scene mode), box_size its full extents along those axes, m.
geometry_msgs/Point centroid
geometry_msgs/Pose box_pose
geometry_msgs/Vector3 box_size
# Points of the object in the input cloud, and what the classifier and the planner saw after the
# filters.
uint32 points
uint32 filtered_points
# Why the object pipeline could not run on it (empty when classified).
string error
