<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T06:56:08.583747+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="field.nod.xml"/>
        <edge-files value="field.edg.xml"/>
    </input>

    <output>
        <output-file value="field.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
        <lefthand value="true"/>
    </processing>

    <junctions>
        <no-turnarounds.except-deadend value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-76.00,-40.00,0.00,116.00" origBoundary="-76.00,-40.00,0.00,116.00" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" speed="5.56" length="9.04" shape="-1.60,-7.37 -1.95,-4.90 -3.02,-3.18 -4.79,-2.21 -7.28,-1.99"/>
    </edge>
    <edge id=":A_1" function="internal">
        <lane id=":A_1_0" index="0" speed="5.56" length="14.41" shape="-1.60,-7.37 -1.60,7.04"/>
    </edge>
    <edge id=":A_2" function="internal">
        <lane id=":A_2_0" index="0" speed="5.56" length="14.41" shape="1.60,7.04 1.60,-7.37"/>
    </edge>
    <edge id=":A_3" function="internal">
        <lane id=":A_3_0" index="0" speed="5.56" length="3.98" shape="1.60,7.04 1.05,3.26 0.96,3.12"/>
    </edge>
    <edge id=":A_6" function="internal">
        <lane id=":A_6_0" index="0" speed="5.56" length="10.29" shape="0.96,3.12 -0.62,0.50 -3.39,-1.25 -7.28,-1.99"/>
    </edge>
    <edge id=":A_4" function="internal">
        <lane id=":A_4_0" index="0" speed="5.56" length="9.30" shape="-7.45,1.21 -4.89,1.69 -3.06,2.82 -1.97,4.60 -1.60,7.04"/>
    </edge>
    <edge id=":A_5" function="internal">
        <lane id=":A_5_0" index="0" speed="5.56" length="14.40" shape="-7.45,1.21 -3.49,0.85 -0.66,-0.70 1.03,-3.44 1.60,-7.37"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="3.90" length="2.58" shape="-1.60,72.80 -1.70,73.50 -2.00,74.00 -2.50,74.30 -3.20,74.40"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="5.56" length="7.74" shape="-3.20,77.60 -1.10,77.30 0.40,76.40 1.30,74.90 1.60,72.80"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="5.56" length="14.40" shape="-77.60,68.80 -77.60,83.20"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="5.56" length="4.07" shape="-77.60,68.80 -77.05,72.65 -76.96,72.80"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="5.56" length="10.13" shape="-76.96,72.80 -75.40,75.40 -72.65,77.05 -68.80,77.60"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="5.56" length="9.03" shape="-68.80,74.40 -71.25,74.05 -73.00,73.00 -74.05,71.25 -74.40,68.80"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="5.56" length="14.19" shape="-68.80,74.40 -72.65,74.95 -75.40,76.60 -77.05,79.35 -77.60,83.20"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="5.56" length="9.03" shape="-74.40,83.20 -74.05,80.75 -73.00,79.00 -71.25,77.95 -68.80,77.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="5.56" length="14.40" shape="-74.40,83.20 -74.40,68.80"/>
    </edge>
    <edge id=":D_0" function="internal">
        <lane id=":D_0_0" index="0" speed="5.56" length="8.04" shape="-72.55,-5.42 -74.76,-5.22 -76.34,-4.36 -77.28,-2.82 -77.60,-0.63"/>
    </edge>
    <edge id=":D_1" function="internal">
        <lane id=":D_1_0" index="0" speed="3.90" length="2.68" shape="-74.40,-0.63 -74.29,-1.36 -73.98,-1.87 -73.45,-2.16 -72.72,-2.22"/>
    </edge>
    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="3.65" length="4.67" shape="-77.60,116.00 -76.80,117.20 -76.00,117.60 -75.20,117.20 -74.40,116.00"/>
    </edge>
    <edge id=":O_0" function="internal">
        <lane id=":O_0_0" index="0" speed="3.65" length="4.67" shape="1.60,-40.00 0.80,-41.20 0.00,-41.60 -0.80,-41.20 -1.60,-40.00"/>
    </edge>

    <edge id="A2B" from="A" to="B" priority="-1">
        <lane id="A2B_0" index="0" speed="5.56" length="65.76" shape="-1.60,7.04 -1.60,72.80"/>
    </edge>
    <edge id="A2D" from="A" to="D" priority="-1">
        <lane id="A2D_0" index="0" speed="5.56" length="65.36" shape="-7.28,-1.99 -72.55,-5.42"/>
    </edge>
    <edge id="A2O" from="A" to="O" priority="-1">
        <lane id="A2O_0" index="0" speed="5.56" length="32.63" shape="1.60,-7.37 1.60,-40.00"/>
    </edge>
    <edge id="B2A" from="B" to="A" priority="-1">
        <lane id="B2A_0" index="0" speed="5.56" length="65.76" shape="1.60,72.80 1.60,7.04"/>
    </edge>
    <edge id="B2C" from="B" to="C" priority="-1">
        <lane id="B2C_0" index="0" speed="5.56" length="65.60" shape="-3.20,74.40 -68.80,74.40"/>
    </edge>
    <edge id="C2B" from="C" to="B" priority="-1">
        <lane id="C2B_0" index="0" speed="5.56" length="65.60" shape="-68.80,77.60 -3.20,77.60"/>
    </edge>
    <edge id="C2D" from="C" to="D" priority="-1">
        <lane id="C2D_0" index="0" speed="5.56" length="69.43" shape="-74.40,68.80 -74.40,-0.63"/>
    </edge>
    <edge id="C2E" from="C" to="E" priority="-1">
        <lane id="C2E_0" index="0" speed="5.56" length="32.80" shape="-77.60,83.20 -77.60,116.00"/>
    </edge>
    <edge id="D2A" from="D" to="A" priority="-1">
        <lane id="D2A_0" index="0" speed="5.56" length="65.36" shape="-72.72,-2.22 -7.45,1.21"/>
    </edge>
    <edge id="D2C" from="D" to="C" priority="-1">
        <lane id="D2C_0" index="0" speed="5.56" length="69.43" shape="-77.60,-0.63 -77.60,68.80"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="-1">
        <lane id="E2C_0" index="0" speed="5.56" length="32.80" shape="-74.40,116.00 -74.40,83.20"/>
    </edge>
    <edge id="O2A" from="O" to="A" priority="-1">
        <lane id="O2A_0" index="0" speed="5.56" length="32.63" shape="-1.60,-40.00 -1.60,-7.37"/>
    </edge>

    <junction id="A" type="priority" x="0.00" y="0.00" incLanes="O2A_0 B2A_0 D2A_0" intLanes=":A_0_0 :A_1_0 :A_2_0 :A_6_0 :A_4_0 :A_5_0" shape="-3.20,-7.37 3.20,-7.37 3.20,7.04 -3.20,7.04 -3.68,4.79 -4.28,3.98 -5.12,3.38 -6.21,2.99 -7.53,2.81 -7.19,-3.58 -4.98,-3.91 -4.20,-4.43 -3.64,-5.17 -3.31,-6.16">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="B" type="priority" x="0.00" y="76.00" incLanes="A2B_0 C2B_0" intLanes=":B_0_0 :B_1_0" shape="-3.20,72.80 3.20,72.80 2.49,76.36 1.60,77.60 0.36,78.49 -1.24,79.02 -3.20,79.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C" type="priority" x="-76.00" y="76.00" incLanes="D2C_0 B2C_0 E2C_0" intLanes=":C_0_0 :C_6_0 :C_2_0 :C_3_0 :C_4_0 :C_5_0" shape="-79.20,68.80 -72.80,68.80 -72.36,71.02 -71.80,71.80 -71.02,72.36 -70.02,72.69 -68.80,72.80 -68.80,79.20 -71.02,79.64 -71.80,80.20 -72.36,80.98 -72.69,81.98 -72.80,83.20 -79.20,83.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="D" type="priority" x="-76.00" y="-4.00" incLanes="A2D_0 C2D_0" intLanes=":D_0_0 :D_1_0" shape="-72.46,-7.02 -72.80,-0.63 -79.20,-0.63 -79.01,-2.68 -78.45,-4.34 -77.52,-5.60 -76.21,-6.47 -74.52,-6.94">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="E" type="priority" x="-76.00" y="116.00" incLanes="C2E_0" intLanes=":E_0_0" shape="-76.00,116.00 -79.20,116.00 -76.00,116.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="O" type="priority" x="0.00" y="-40.00" incLanes="A2O_0" intLanes=":O_0_0" shape="0.00,-40.00 3.20,-40.00 0.00,-40.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":A_6_0" type="internal" x="0.96" y="3.12" incLanes=":A_3_0 O2A_0" intLanes=":A_0_0 :A_1_0 :A_5_0"/>
    <junction id=":C_6_0" type="internal" x="-76.96" y="72.80" incLanes=":C_1_0 E2C_0" intLanes=":C_3_0 :C_4_0 :C_5_0"/>

    <connection from="A2B" to="B2C" fromLane="0" toLane="0" via=":B_0_0" dir="l" state="M"/>
    <connection from="A2D" to="D2C" fromLane="0" toLane="0" via=":D_0_0" dir="r" state="M"/>
    <connection from="A2O" to="O2A" fromLane="0" toLane="0" via=":O_0_0" dir="T" state="M"/>
    <connection from="B2A" to="A2O" fromLane="0" toLane="0" via=":A_2_0" dir="s" state="M"/>
    <connection from="B2A" to="A2D" fromLane="0" toLane="0" via=":A_3_0" dir="r" state="m"/>
    <connection from="B2C" to="C2D" fromLane="0" toLane="0" via=":C_2_0" dir="l" state="m"/>
    <connection from="B2C" to="C2E" fromLane="0" toLane="0" via=":C_3_0" dir="r" state="m"/>
    <connection from="C2B" to="B2A" fromLane="0" toLane="0" via=":B_1_0" dir="r" state="M"/>
    <connection from="C2D" to="D2A" fromLane="0" toLane="0" via=":D_1_0" dir="l" state="M"/>
    <connection from="C2E" to="E2C" fromLane="0" toLane="0" via=":E_0_0" dir="T" state="M"/>
    <connection from="D2A" to="A2B" fromLane="0" toLane="0" via=":A_4_0" dir="l" state="m"/>
    <connection from="D2A" to="A2O" fromLane="0" toLane="0" via=":A_5_0" dir="r" state="m"/>
    <connection from="D2C" to="C2E" fromLane="0" toLane="0" via=":C_0_0" dir="s" state="M"/>
    <connection from="D2C" to="C2B" fromLane="0" toLane="0" via=":C_1_0" dir="r" state="m"/>
    <connection from="E2C" to="C2B" fromLane="0" toLane="0" via=":C_4_0" dir="l" state="M"/>
    <connection from="E2C" to="C2D" fromLane="0" toLane="0" via=":C_5_0" dir="s" state="M"/>
    <connection from="O2A" to="A2D" fromLane="0" toLane="0" via=":A_0_0" dir="l" state="M"/>
    <connection from="O2A" to="A2B" fromLane="0" toLane="0" via=":A_1_0" dir="s" state="M"/>

    <connection from=":A_0" to="A2D" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_1" to="A2B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_2" to="A2O" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_3" to="A2D" fromLane="0" toLane="0" via=":A_6_0" dir="r" state="m"/>
    <connection from=":A_6" to="A2D" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_4" to="A2B" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_5" to="A2O" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_0" to="B2C" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_1" to="B2A" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_0" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="C2B" fromLane="0" toLane="0" via=":C_6_0" dir="r" state="m"/>
    <connection from=":C_6" to="C2B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_2" to="C2D" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="C2B" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_5" to="C2D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_0" to="D2C" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D_1" to="D2A" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E_0" to="E2C" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":O_0" to="O2A" fromLane="0" toLane="0" dir="T" state="M"/>

</net>
