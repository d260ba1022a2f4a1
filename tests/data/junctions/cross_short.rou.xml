<?xml version="1.0" encoding="UTF-8"?>
<!-- Through traffic on the major street of cross_short.net.xml (column B, edges of 9 m between junctions
     30 m apart), both ways, one car every 9 s each way at the speed limit. -->
<routes>
  <flow id="up" begin="0" end="600" period="9" from="B0B1" to="B3B4" departSpeed="max" departLane="best"/>
  <flow id="down" begin="4.5" end="600" period="9" from="B4B3" to="B1B0" departSpeed="max" departLane="best"/>
</routes>
