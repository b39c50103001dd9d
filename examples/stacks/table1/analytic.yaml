# The closed-form solution of the simplified Foot CoPs problem (paper §3.5, eq. 12)
# on the Foot CoPs setting of foot_cops.yaml; rows whose wrench breaks the
# assumptions (shear or twist beyond `tolerance`, ZMP outside the ankle strip,
# CoPs outside a foot) are answered not_applicable with the reason.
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
solver: {type: analytic}
wrenches: ../../motions/reaching.csv
