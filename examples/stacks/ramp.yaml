# Uneven terrain (paper §5): the right foot stands on a 10° ramp rising
# towards +x, its sole 2 cm higher than the left one. Frames as in
# double_support.yaml; the right foot's frame is pitched by −10° about y
# (URDF rpy), so its local z is the ramp's normal.
reference_point: [0, 0, 0]
contacts:
  - name: left_foot
    type: polygon
    position: [0.0, 0.1, 0.0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
  - name: right_foot
    type: polygon
    position: [0.0, -0.1, 0.02]
    rpy: [0, -0.17453292519943295, 0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
objectives:
  - {type: ankle_effort, weight: 1.0}
solver: {type: interior_point}
wrenches: ../motions/reaching.csv
