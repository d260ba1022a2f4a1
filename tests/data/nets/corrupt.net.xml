<?xml version="1.0"?>
<net version="1.9">
  <edge id="a" from="n0" to="n1">
    <lane id="a_0" index="0" shape="0,0 10,
