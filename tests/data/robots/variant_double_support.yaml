# The double-support stack on the test suite's variant humanoid (four spheres
# under each sole, at the polygon's vertices; its own link and joint names).
reference_point: [0, 0, 0]
robot: {urdf: variant_humanoid.urdf}
contacts:
  - name: left_foot
    type: polygon
    link: h2_left_foot
    offset: {position: [0, 0, -0.08]}
    rectangle: [0.22, 0.12]
    rectangle_center: [0.035, 0.0]
    friction: 0.7
    effort_point: {joint: h2_left_ankle_roll}
  - name: right_foot
    type: polygon
    link: h2_right_foot
    offset: {position: [0, 0, -0.08]}
    rectangle: [0.22, 0.12]
    rectangle_center: [0.035, 0.0]
    friction: 0.7
    effort_point: {joint: h2_right_ankle_roll}
objectives:
  - {type: ankle_effort, weight: 1.0}
solver: {type: interior_point}
