<?xml version="1.0" encoding="UTF-8"?>
<!-- SUMO's own traffic on sumo_nets/open2.net.xml: a flow of cars slower than the ego along the whole road. -->
<routes>
  <vType id="car" length="4.5" width="1.8" maxSpeed="9" accel="2.6" decel="4.5" sigma="0"/>
  <flow id="cars" type="car" from="in" to="out" begin="0" end="120" period="7" departLane="random" departSpeed="max"/>
</routes>
