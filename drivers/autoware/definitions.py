"""Autoware message and service definitions (ROS 2 .msg text) that rosbags' Jazzy store lacks.

Texts follow autoware_msgs 1.12 (perception, vehicle) and autoware_adapi_msgs 1.9 (routing;
operation mode: `autoware_adapi_v1_msgs/operation_mode/msg/OperationModeState.msg` (its mode is
a uint8) and `operation_mode/srv/ChangeOperationMode.srv`, autowarefoundation/autoware_adapi_msgs);
`tests/test_autoware_types.py` checks the RIHS01 hashes rosbags computes from them against the
facts. Constants are kept where the wire meaning depends on them; they do not enter the hash.
"""

from __future__ import annotations

from typing import Final

_PERCEPTION: Final = "autoware_perception_msgs/msg/"

MESSAGES: Final[dict[str, str]] = {
    _PERCEPTION + "ObjectClassification": """
uint8 UNKNOWN = 0
uint8 CAR = 1
uint8 TRUCK = 2
uint8 BUS = 3
uint8 TRAILER = 4
uint8 MOTORCYCLE = 5
uint8 BICYCLE = 6
uint8 PEDESTRIAN = 7
uint8 ANIMAL = 8
uint8 HAZARD = 9
uint8 OVER_DRIVABLE = 10
uint8 UNDER_DRIVABLE = 11
uint8 label
float32 probability
""",
    _PERCEPTION + "Shape": """
uint8 BOUNDING_BOX=0
uint8 CYLINDER=1
uint8 POLYGON=2
uint8 type
geometry_msgs/Polygon footprint
geometry_msgs/Vector3 dimensions
""",
    _PERCEPTION + "DetectedObjectKinematics": """
uint8 UNAVAILABLE=0
uint8 SIGN_UNKNOWN=1
uint8 AVAILABLE=2
geometry_msgs/PoseWithCovariance pose_with_covariance
bool has_position_covariance
uint8 orientation_availability
geometry_msgs/TwistWithCovariance twist_with_covariance
bool has_twist
bool has_twist_covariance
""",
    _PERCEPTION + "DetectedObject": """
float32 existence_probability
ObjectClassification[] classification
DetectedObjectKinematics kinematics
Shape shape
""",
    _PERCEPTION + "DetectedObjects": """
std_msgs/Header header
DetectedObject[] objects
""",
    _PERCEPTION + "TrackedObjectKinematics": """
uint8 UNAVAILABLE=0
uint8 SIGN_UNKNOWN=1
uint8 AVAILABLE=2
geometry_msgs/PoseWithCovariance pose_with_covariance
geometry_msgs/TwistWithCovariance twist_with_covariance
geometry_msgs/AccelWithCovariance acceleration_with_covariance
uint8 orientation_availability
bool is_stationary
""",
    _PERCEPTION + "TrackedObject": """
unique_identifier_msgs/UUID object_id
float32 existence_probability
ObjectClassification[] classification
TrackedObjectKinematics kinematics
Shape shape
""",
    _PERCEPTION + "TrackedObjects": """
std_msgs/Header header
TrackedObject[] objects
""",
    "autoware_vehicle_msgs/msg/VelocityReport": """
std_msgs/Header header
float32 longitudinal_velocity
float32 lateral_velocity
float32 heading_rate
""",
    "autoware_adapi_v1_msgs/msg/ResponseStatus": """
uint16 UNKNOWN = 50000
uint16 SERVICE_UNREADY = 50001
uint16 SERVICE_TIMEOUT = 50002
uint16 TRANSFORM_ERROR = 50003
uint16 PARAMETER_ERROR = 50004
uint16 DEPRECATED = 60000
uint16 NO_EFFECT = 60001
bool success
uint16 code
string message
""",
    "autoware_adapi_v1_msgs/msg/RouteOption": """
bool allow_goal_modification
""",
    "autoware_adapi_v1_msgs/msg/RouteState": """
uint16 UNKNOWN = 0
uint16 UNSET = 1
uint16 SET = 2
uint16 ARRIVED = 3
uint16 CHANGING = 4
builtin_interfaces/Time stamp
uint16 state
""",
    "autoware_adapi_v1_msgs/msg/OperationModeState": """
uint8 UNKNOWN = 0
uint8 STOP = 1
uint8 AUTONOMOUS = 2
uint8 LOCAL = 3
uint8 REMOTE = 4
builtin_interfaces/Time stamp
uint8 mode
bool is_autoware_control_enabled
bool is_in_transition
bool is_stop_mode_available
bool is_autonomous_mode_available
bool is_local_mode_available
bool is_remote_mode_available
""",
}

_ROUTE_POINTS_REQUEST: Final = """
std_msgs/Header header
autoware_adapi_v1_msgs/RouteOption option
geometry_msgs/Pose goal
geometry_msgs/Pose[] waypoints
"""
_ROUTE_POINTS_RESPONSE: Final = """
uint16 ERROR_ROUTE_EXISTS = 1
uint16 ERROR_INVALID_STATE = 1
uint16 ERROR_PLANNER_UNREADY = 2
uint16 ERROR_PLANNER_FAILED = 3
uint16 ERROR_REROUTE_FAILED = 4
autoware_adapi_v1_msgs/ResponseStatus status
"""

# Service type -> (request text, response text). An empty request carries the member rosidl adds.
# /api/routing/change_route_points has no type of its own: the AD API serves it as SetRoutePoints.
SERVICES: Final[dict[str, tuple[str, str]]] = {
    "autoware_adapi_v1_msgs/srv/SetRoutePoints": (_ROUTE_POINTS_REQUEST, _ROUTE_POINTS_RESPONSE),
    "autoware_adapi_v1_msgs/srv/ClearRoute": (
        "uint8 structure_needs_at_least_one_member\n",
        "autoware_adapi_v1_msgs/ResponseStatus status\n",
    ),
    # /api/operation_mode/change_to_{stop,autonomous,local,remote}: the mode is in the name.
    "autoware_adapi_v1_msgs/srv/ChangeOperationMode": (
        "uint8 structure_needs_at_least_one_member\n",
        "uint16 ERROR_NOT_AVAILABLE = 1\nuint16 ERROR_IN_TRANSITION = 2\n"
        "autoware_adapi_v1_msgs/ResponseStatus status\n",
    ),
}
