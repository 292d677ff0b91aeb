<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:41:46.093207+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="tjunction.nod.xml"/>
        <edge-files value="tjunction.edg.xml"/>
        <connection-files value="tjunction.con.xml"/>
    </input>

    <output>
        <output-file value="tjunction.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-120.00,200.00,120.00" origBoundary="0.00,-120.00,200.00,120.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="4.00" shape="198.00,19.00 198.00,15.00"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="4.00" shape="202.00,15.00 202.00,19.00"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="CJ JC">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="196.00,17.00 204.00,17.00" outlineShape="195.90,15.00 204.10,15.00 205.00,19.00 208.00,19.00 208.00,15.00 204.00,15.00 204.00,19.00 196.00,19.00"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="196.00,19.00 196.00,15.00 192.00,15.00 192.00,19.00 196.00,19.00"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="204.00,19.00 208.00,19.00 208.00,15.00 204.00,15.00 204.00,19.00"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="7.50" length="12.10" width="4.00" shape="198.00,9.50 197.53,6.22 196.12,3.88 193.78,2.47 190.50,2.00"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.00" width="4.00" shape="198.00,9.50 198.00,-9.50"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.00" width="4.00" shape="202.00,-9.50 202.00,9.50"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="9.13" length="5.71" width="4.00" shape="202.00,-9.50 201.28,-4.47 200.96,-3.93"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="9.13" length="12.84" width="4.00" shape="200.96,-3.93 199.12,-0.88 195.53,1.28 190.50,2.00"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="7.50" length="12.10" width="4.00" shape="190.50,-2.00 193.78,-2.47 196.12,-3.88 197.53,-6.22 198.00,-9.50"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="9.13" length="18.55" width="4.00" shape="190.50,-2.00 195.53,-1.28 199.12,0.88 201.28,4.47 202.00,9.50"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.95" width="4.00" shape="190.50,4.00 190.50,8.00 192.00,9.50 196.00,9.50 195.85,7.82 195.39,6.44 194.62,5.38 193.56,4.61 192.18,4.15"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="19.00" width="4.00" shape="204.00,9.50 208.00,9.50 208.00,-9.50 204.00,-9.50"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.95" width="4.00" shape="196.00,-9.50 192.00,-9.50 190.50,-8.00 190.50,-4.00 192.18,-4.15 193.56,-4.61 194.62,-5.38 195.39,-6.44 195.85,-7.82"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.00" width="4.00" shape="196.00,120.00 192.00,120.00 208.00,120.00 204.00,120.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.00" width="4.00" shape="204.00,-120.00 208.00,-120.00 192.00,-120.00 196.00,-120.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.00" width="4.00" shape="0.00,-4.00 0.00,-8.00 0.00,8.00 0.00,4.00"/>
    </edge>
    <edge id=":X_0" function="internal">
        <lane id=":X_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="4.00" shape="104.50,2.00 100.50,2.00"/>
    </edge>
    <edge id=":X_1" function="internal">
        <lane id=":X_1_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="4.00" shape="100.50,-2.00 104.50,-2.00"/>
    </edge>
    <edge id=":X_c0" function="crossing" crossingEdges="XW WX">
        <lane id=":X_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="102.50,4.00 102.50,-4.00" outlineShape="100.50,4.10 100.50,-4.10 104.50,-5.00 104.50,-8.00 100.50,-8.00 100.50,-4.00 104.50,-4.00 104.50,4.00"/>
    </edge>
    <edge id=":X_w0" function="walkingarea">
        <lane id=":X_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="104.50,4.00 100.50,4.00 100.50,8.00 104.50,8.00 104.50,4.00"/>
    </edge>
    <edge id=":X_w1" function="walkingarea">
        <lane id=":X_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="104.50,-4.00 104.50,-8.00 100.50,-8.00 100.50,-4.00 104.50,-4.00"/>
    </edge>

    <edge id="CJ" from="C" to="J" priority="3">
        <lane id="CJ_0" index="0" allow="pedestrian" speed="13.89" length="5.50" width="4.00" shape="194.00,15.00 194.00,9.50"/>
        <lane id="CJ_1" index="1" disallow="pedestrian" speed="13.89" length="5.50" width="4.00" shape="198.00,15.00 198.00,9.50"/>
    </edge>
    <edge id="CN" from="C" to="N" priority="3">
        <lane id="CN_0" index="0" allow="pedestrian" speed="13.89" length="101.00" width="4.00" shape="206.00,19.00 206.00,120.00"/>
        <lane id="CN_1" index="1" disallow="pedestrian" speed="13.89" length="101.00" width="4.00" shape="202.00,19.00 202.00,120.00"/>
    </edge>
    <edge id="JC" from="J" to="C" priority="3">
        <lane id="JC_0" index="0" allow="pedestrian" speed="13.89" length="5.50" width="4.00" shape="206.00,9.50 206.00,15.00"/>
        <lane id="JC_1" index="1" disallow="pedestrian" speed="13.89" length="5.50" width="4.00" shape="202.00,9.50 202.00,15.00"/>
    </edge>
    <edge id="JS" from="J" to="S" priority="3">
        <lane id="JS_0" index="0" allow="pedestrian" speed="13.89" length="110.50" width="4.00" shape="194.00,-9.50 194.00,-120.00"/>
        <lane id="JS_1" index="1" disallow="pedestrian" speed="13.89" length="110.50" width="4.00" shape="198.00,-9.50 198.00,-120.00"/>
    </edge>
    <edge id="JX" from="J" to="X" priority="2">
        <lane id="JX_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="4.00" shape="190.50,6.00 104.50,6.00"/>
        <lane id="JX_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="4.00" shape="190.50,2.00 104.50,2.00"/>
    </edge>
    <edge id="NC" from="N" to="C" priority="3">
        <lane id="NC_0" index="0" allow="pedestrian" speed="13.89" length="101.00" width="4.00" shape="194.00,120.00 194.00,19.00"/>
        <lane id="NC_1" index="1" disallow="pedestrian" speed="13.89" length="101.00" width="4.00" shape="198.00,120.00 198.00,19.00"/>
    </edge>
    <edge id="SJ" from="S" to="J" priority="3">
        <lane id="SJ_0" index="0" allow="pedestrian" speed="13.89" length="110.50" width="4.00" shape="206.00,-120.00 206.00,-9.50"/>
        <lane id="SJ_1" index="1" disallow="pedestrian" speed="13.89" length="110.50" width="4.00" shape="202.00,-120.00 202.00,-9.50"/>
    </edge>
    <edge id="WX" from="W" to="X" priority="2">
        <lane id="WX_0" index="0" allow="pedestrian" speed="13.89" length="100.50" width="4.00" shape="0.00,-6.00 100.50,-6.00"/>
        <lane id="WX_1" index="1" disallow="pedestrian" speed="13.89" length="100.50" width="4.00" shape="0.00,-2.00 100.50,-2.00"/>
    </edge>
    <edge id="XJ" from="X" to="J" priority="2">
        <lane id="XJ_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="4.00" shape="104.50,-6.00 190.50,-6.00"/>
        <lane id="XJ_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="4.00" shape="104.50,-2.00 190.50,-2.00"/>
    </edge>
    <edge id="XW" from="X" to="W" priority="2">
        <lane id="XW_0" index="0" allow="pedestrian" speed="13.89" length="100.50" width="4.00" shape="100.50,6.00 0.00,6.00"/>
        <lane id="XW_1" index="1" disallow="pedestrian" speed="13.89" length="100.50" width="4.00" shape="100.50,2.00 0.00,2.00"/>
    </edge>

    <junction id="C" type="priority" x="200.00" y="17.00" incLanes="NC_0 NC_1 JC_0 JC_1 :C_w0_0" intLanes=":C_0_0 :C_1_0 :C_c0_0" shape="192.00,19.00 208.00,19.00 208.00,15.00 192.00,15.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="J" type="priority" x="200.00" y="0.00" incLanes="CJ_0 CJ_1 SJ_0 SJ_1 XJ_0 XJ_1" intLanes=":J_0_0 :J_1_0 :J_2_0 :J_6_0 :J_4_0 :J_5_0" shape="192.00,9.50 208.00,9.50 208.00,-9.50 192.00,-9.50 191.83,-8.67 191.62,-8.38 191.33,-8.17 190.96,-8.04 190.50,-8.00 190.50,8.00 191.33,8.17 191.62,8.38 191.83,8.67 191.96,9.04">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="200.00" y="120.00" incLanes="CN_0 CN_1" intLanes="" shape="200.00,120.00 208.00,120.00 200.00,120.00"/>
    <junction id="S" type="dead_end" x="200.00" y="-120.00" incLanes="JS_0 JS_1" intLanes="" shape="200.00,-120.00 192.00,-120.00 200.00,-120.00"/>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="XW_0 XW_1" intLanes="" shape="0.00,0.00 0.00,8.00 0.00,0.00"/>
    <junction id="X" type="priority" x="102.50" y="0.00" incLanes="JX_0 JX_1 WX_0 WX_1 :X_w0_0" intLanes=":X_0_0 :X_1_0 :X_c0_0" shape="104.50,8.00 104.50,-8.00 100.50,-8.00 100.50,8.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>

    <junction id=":J_6_0" type="internal" x="200.96" y="-3.93" incLanes=":J_3_0 CJ_1" intLanes=":J_0_0 :J_1_0 :J_5_0"/>

    <connection from="CJ" to="JX" fromLane="1" toLane="1" via=":J_0_0" dir="r" state="M"/>
    <connection from="CJ" to="JS" fromLane="1" toLane="1" via=":J_1_0" dir="s" state="M"/>
    <connection from="JC" to="CN" fromLane="1" toLane="1" via=":C_1_0" dir="s" state="M"/>
    <connection from="JX" to="XW" fromLane="1" toLane="1" via=":X_0_0" dir="s" state="M"/>
    <connection from="NC" to="CJ" fromLane="1" toLane="1" via=":C_0_0" dir="s" state="M"/>
    <connection from="SJ" to="JC" fromLane="1" toLane="1" via=":J_2_0" dir="s" state="M"/>
    <connection from="SJ" to="JX" fromLane="1" toLane="1" via=":J_3_0" dir="l" state="m"/>
    <connection from="WX" to="XJ" fromLane="1" toLane="1" via=":X_1_0" dir="s" state="M"/>
    <connection from="XJ" to="JS" fromLane="1" toLane="1" via=":J_4_0" dir="r" state="m"/>
    <connection from="XJ" to="JC" fromLane="1" toLane="1" via=":J_5_0" dir="l" state="m"/>

    <connection from=":C_0" to="CJ" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_1" to="CN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_0" to="JX" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_1" to="JS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_2" to="JC" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_3" to="JX" fromLane="0" toLane="1" via=":J_6_0" dir="l" state="m"/>
    <connection from=":J_6" to="JX" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_4" to="JS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_5" to="JC" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":X_0" to="XW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":X_1" to="XJ" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":C_c0" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C_w0" to="CJ" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="NC" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to="CN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="JC" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to="JX" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CJ" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to="JC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="SJ" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to="JS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="XJ" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="NC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CN" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="SJ" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="JS" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="WX" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="XW" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_c0" to=":X_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_w0" to=":X_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":X_w0" to="XW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="JX" to=":X_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_w1" to="XJ" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="WX" to=":X_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
