# The paper's Foot CoPs formulation (§3) on the double-support setting of
# ../double_support.yaml: per foot one CoP inside the sole, one force and a
# normal moment (torsional friction eq. 8), minimum ankle effort (eq. 11).
# Non-convex: Ipopt finds local optima, reported `suboptimal` with the reason.
reference_point: [0, 0, 0]
contacts:
  - name: left_foot
    type: surface
    position: [0.0, 0.1, 0.0]
    rpy: [0, 0, 0]
    vertices: [[0.14, 0.06], [-0.08, 0.06], [-0.08, -0.06], [0.14, -0.06]]
    friction: 0.7
    torsional_friction: 0.02
    effort_point: [0.0, 0.0, 0.08]
  - name: right_foot
    type: surface
    position: [0.0, -0.1, 0.0]
    rpy: [0, 0, 0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    torsional_friction: 0.02
    effort_point: [0.0, 0.0, 0.08]
objectives:
  - {type: ankle_effort, weight: 1.0}
solver: {type: ipopt}
wrenches: ../../motions/reaching.csv
