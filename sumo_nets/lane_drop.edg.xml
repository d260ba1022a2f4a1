<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="three" from="a" to="b" numLanes="3" width="3.5" speed="20.0"/>
    <edge id="two" from="b" to="c" numLanes="2" width="3.5" speed="20.0"/>
</edges>
