# The paper's double support (double_support.yaml) with the friction cone
# linearised as QP-based distributors do: every vertex force keeps to a
# 4-facet pyramid, |fx|, |fy| ≤ μ cos(π/4) fz, inscribed in the exact cone, so
# no answer uses more friction than μ. `inner: false` circumscribes it
# instead; more facets approach the cone (docs/config.md, docs/performance.md).
reference_point: [0, 0, 0]
contacts:
  - name: left_foot
    type: polygon
    position: [0.0, 0.1, 0.0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    friction_model: {type: pyramid, facets: 4, inner: true}
    effort_point: [0.0, 0.0, 0.08]
  - name: right_foot
    type: polygon
    position: [0.0, -0.1, 0.0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    friction_model: {type: pyramid, facets: 4, inner: true}
    effort_point: [0.0, 0.0, 0.08]
objectives:
  - {type: ankle_effort, weight: 1.0}
solver: {type: interior_point}
wrenches: ../motions/reaching.csv
