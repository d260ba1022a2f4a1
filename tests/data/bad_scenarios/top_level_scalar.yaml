# expect: expected a map at the top level
just some words
