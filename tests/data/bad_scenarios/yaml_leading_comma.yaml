# expect: expected a map at the top level
 ,name: x
