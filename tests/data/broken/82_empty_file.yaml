# expect: the config is empty

