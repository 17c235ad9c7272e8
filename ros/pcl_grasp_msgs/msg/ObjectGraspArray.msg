# Every object pcl_grasp_node found in one cloud: the cloud's stamp, and its frame_id (or the
# node's ~target_frame when set).
std_msgs/Header header
ObjectGrasp[] objects

# The table the objects stand on (scene mode): a x + b y + c z + d = 0 in the header's frame,
# (a, b, c) of unit length pointing up. table_found false: no table (warnings say why), or
# single-object mode.
bool table_found
float64[4] table_coefficients

# Frame-level problems that did not stop the run (no table, objects left out).
string[] warnings
# The library call's own time for this cloud (ScenePipeline::run or Pipeline::run), and the
# node's whole callback from receiving the message to publishing, ms.
float64 pipeline_ms
float64 callback_ms
