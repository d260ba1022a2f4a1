# expect: expected a map at the top level
