# expect: contacts: expected a non-empty list of contacts
contacts: []
objectives:
  - {type: force_norm}
