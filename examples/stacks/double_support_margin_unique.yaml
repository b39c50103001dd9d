# double_support_margin.yaml with double_support_unique.yaml's tie-break and
# polish_all: the CoP-margin penalties of §6 (r1 = 30) with one optimum,
# returned to rounding.
reference_point: [0, 0, 0]
contacts:
  - name: left_foot
    type: polygon
    position: [0.0, 0.1, 0.0]
    rpy: [0, 0, 0]
    vertices: [[0.14, 0.06], [-0.08, 0.06], [-0.08, -0.06], [0.14, -0.06]]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
  - name: right_foot
    type: polygon
    position: [0.0, -0.1, 0.0]
    rpy: [0, 0, 0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
objectives:
  - {type: ankle_effort, weight: 1.0}
  - {type: force_norm, name: tie_break, weight: 1.0e-4, axis_weights: [1, 1, 0]}   # as in double_support_unique.yaml
  - {type: cop_margin, rho0: 5000, rho1: 10, r1: 30}   # r0 defaults to r1 / 150 = 0.2
solver: {type: interior_point, polish_all: true}
wrenches: ../motions/reaching.csv
