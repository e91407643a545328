<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's field (Section IV): one lane each way, 20 km/h (5.5556 m/s) everywhere.
     Two-way roads are pairs of edges named <from>2<to>; no sidewalks (pedestrians are DT objects). -->
<edges>
    <edge id="O2A" from="O" to="A" numLanes="1" speed="5.5556"/>
    <edge id="A2O" from="A" to="O" numLanes="1" speed="5.5556"/>
    <edge id="A2B" from="A" to="B" numLanes="1" speed="5.5556"/>
    <edge id="B2A" from="B" to="A" numLanes="1" speed="5.5556"/>
    <edge id="B2C" from="B" to="C" numLanes="1" speed="5.5556"/>
    <edge id="C2B" from="C" to="B" numLanes="1" speed="5.5556"/>
    <edge id="A2D" from="A" to="D" numLanes="1" speed="5.5556"/>
    <edge id="D2A" from="D" to="A" numLanes="1" speed="5.5556"/>
    <edge id="D2C" from="D" to="C" numLanes="1" speed="5.5556"/>
    <edge id="C2D" from="C" to="D" numLanes="1" speed="5.5556"/>
    <edge id="C2E" from="C" to="E" numLanes="1" speed="5.5556"/>
    <edge id="E2C" from="E" to="C" numLanes="1" speed="5.5556"/>
</edges>
