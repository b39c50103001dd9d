# The double-support stack of ../double_support.yaml plus the paper's CoP-margin
# penalties (§6, eq. 22 + 23) with its figure-9 parameters at r1 = 60:
# ρ0 = 5000, ρ1 = 10, r0 = r1 / 150. See docs/formulation.md (figure 9).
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
  - {type: cop_margin, rho0: 5000, rho1: 10, r1: 60}   # r0 defaults to r1 / 150
solver: {type: interior_point}
wrenches: ../../motions/reaching.csv
