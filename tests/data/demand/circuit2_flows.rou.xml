<?xml version="1.0" encoding="UTF-8"?>
<!-- SUMO's own traffic on sumo_nets/circuit2.net.xml: a flow of slow cars and trucks (a vTypeDistribution)
     that enters at the start of `top`, half a lap ahead of an ego starting at s = 0, and drives four laps with
     SUMO's car-following and lane-change models. -->
<routes>
  <vTypeDistribution id="mix">
    <vType id="car" length="4.5" width="1.8" maxSpeed="10" accel="2.6" decel="4.5" sigma="0" probability="0.7"/>
    <vType id="truck" vClass="truck" length="8.0" width="2.4" maxSpeed="8" accel="1.2" decel="4.0" sigma="0"
           probability="0.3"/>
  </vTypeDistribution>
  <route id="loop" edges="top west bottom east" repeat="4"/>
  <flow id="slow" type="mix" route="loop" begin="0" end="40" period="8" departLane="random" departSpeed="max"/>
</routes>
