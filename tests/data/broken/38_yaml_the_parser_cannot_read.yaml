# expect: test:3:2: YAML syntax: text the YAML parser cannot read
  contacts: 1
 ,
