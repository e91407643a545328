<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T07:31:29.353869+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.length value="130"/>
        <grid.x-number value="10"/>
        <grid.y-number value="9"/>
    </grid_network>

    <input>
        <type-files value="city.typ.xml"/>
    </input>

    <output>
        <output-file value="city.net.xml"/>
    </output>

    <processing>
        <perturb-x value="25"/>
        <perturb-y value="25"/>
        <random-type value="true"/>
        <lefthand value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.type value="priority"/>
    </building_defaults>

    <junctions>
        <no-turnarounds.except-deadend value="true"/>
    </junctions>

    <random_number>
        <seed value="3"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="53.88,50.77" convBoundary="0.00,-0.00,1267.61,1113.74" origBoundary="-53.88,-50.77,1213.73,1062.97" projParameter="!"/>

    <type id="arterial" priority="3" numLanes="2" speed="16.67"/>
    <type id="local" priority="1" numLanes="1" speed="11.11"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="9.39" length="17.73" shape="61.59,58.08 58.60,59.12 56.29,61.87 54.65,66.32 53.69,72.48"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="6.54" length="8.11" shape="56.87,72.76 57.36,70.63 58.40,69.08 59.99,68.09 62.13,67.67"/>
        <lane id=":A0_1_1" index="1" speed="7.37" length="10.57" shape="56.87,72.76 57.46,69.23 58.50,66.67 60.00,65.08 61.95,64.47"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="23.29" shape="44.12,179.81 43.40,184.25 42.47,189.87 42.20,196.34 43.48,203.33"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="23.29" shape="44.12,179.81 43.87,184.09 43.99,189.37 44.77,195.50 46.52,202.33"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="8.27" length="18.71" shape="44.12,179.81 44.29,185.69 46.01,189.55 49.29,191.39 54.12,191.21"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="5.96" length="9.09" shape="52.79,184.95 50.19,185.13 48.41,184.38 47.45,182.70 47.31,180.09"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.89" length="24.09" shape="52.79,184.95 46.83,187.24 43.29,191.07 42.18,196.43 43.48,203.33"/>
        <lane id=":A1_4_1" index="1" speed="8.73" length="18.52" shape="53.46,188.08 48.95,189.84 46.30,192.80 45.49,196.96 46.52,202.33"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="7.39" length="12.95" shape="49.56,201.33 48.80,197.49 49.30,194.52 51.07,192.43 54.12,191.21"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="11.11" length="21.43" shape="49.56,201.33 48.49,196.71 47.69,190.80 47.26,184.84 47.31,180.09"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="7.76" length="10.07" shape="86.01,289.93 82.70,289.69 80.16,288.97 78.38,287.76 77.36,286.08"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="10.27" length="17.52" shape="86.01,289.93 81.56,290.53 77.88,292.34 74.95,295.34 72.78,299.55"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="8.53" length="11.85" shape="78.78,301.78 80.44,298.00 82.20,295.29 84.05,293.67 86.01,293.13"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="13.89" length="15.02" shape="75.78,300.67 77.33,296.15 78.12,292.57 78.13,289.39 77.36,286.08"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="12.81" length="11.93" shape="71.28,288.07 72.52,291.53 73.36,294.12 73.54,296.55 72.78,299.55"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="9.08" length="2.61" shape="74.32,287.07 75.60,289.36"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="9.08" length="11.48" shape="75.60,289.36 75.80,289.72 78.24,291.62 81.64,292.75 86.01,293.13"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="20.18" shape="40.98,385.16 39.48,388.89 38.02,393.27 37.25,398.61 37.84,405.23"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="20.18" shape="40.98,385.16 39.98,388.83 39.61,393.06 39.92,398.20 40.98,404.59"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="9.59" length="3.61" shape="40.98,385.16 40.62,388.75"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="9.59" length="16.31" shape="40.62,388.75 40.60,388.97 42.37,392.59 46.28,396.01 52.34,399.24"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="7.65" length="12.32" shape="53.62,396.31 50.00,394.34 47.68,392.20 46.68,389.88 46.98,387.39"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="8.14" length="21.58" shape="53.62,396.31 46.95,394.24 42.61,394.93 40.62,398.39 40.98,404.59"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="5.58" length="9.35" shape="47.25,403.33 47.04,400.48 47.82,398.84 49.59,398.43 52.34,399.24"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="16.67" length="17.23" shape="47.25,403.33 46.15,398.59 45.48,395.23 45.63,391.93 46.98,387.39"/>
        <lane id=":A3_6_1" index="1" speed="16.67" length="17.23" shape="44.11,403.96 42.92,398.71 42.24,394.97 42.46,391.31 43.98,386.27"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="9.28" length="13.78" shape="83.54,535.29 79.04,534.16 75.68,532.64 73.47,530.73 72.39,528.44"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="8.84" length="22.80" shape="82.96,538.44 76.30,538.15 72.02,540.17 70.11,544.50 70.58,551.15"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="5.83" length="9.13" shape="76.84,549.82 76.65,547.16 77.42,545.42 79.13,544.61 81.80,544.73"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="16.67" length="21.86" shape="76.84,549.82 72.39,528.44"/>
        <lane id=":A4_3_1" index="1" speed="16.67" length="21.86" shape="73.71,550.49 69.26,529.07"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="16.67" length="21.93" shape="62.98,530.33 67.45,551.81"/>
        <lane id=":A4_5_1" index="1" speed="16.67" length="21.93" shape="66.12,529.70 70.58,551.15"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="11.45" length="3.95" shape="66.12,529.70 67.61,533.36"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="11.45" length="17.43" shape="67.61,533.36 67.83,533.90 71.11,537.28 75.96,539.84 82.38,541.58"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="6.93" length="8.11" shape="113.69,704.24 111.79,703.78 110.29,702.73 109.17,701.09 108.44,698.87"/>
    </edge>
    <edge id=":A5_1" function="internal">
        <lane id=":A5_1_0" index="0" speed="9.78" length="14.51" shape="113.69,704.24 109.24,704.25 105.62,705.07 102.81,706.67 100.82,709.07"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="8.53" length="10.88" shape="103.61,710.64 105.03,709.01 107.14,707.93 109.94,707.40 113.43,707.43"/>
    </edge>
    <edge id=":A5_3" function="internal">
        <lane id=":A5_3_0" index="0" speed="11.98" length="11.64" shape="103.61,710.64 105.08,707.84 105.82,705.52 105.88,702.97 105.31,699.53"/>
    </edge>
    <edge id=":A5_4" function="internal">
        <lane id=":A5_4_0" index="0" speed="9.37" length="8.16" shape="99.05,700.86 99.42,702.87 99.42,704.32 98.99,705.69 98.03,707.50"/>
        <lane id=":A5_4_1" index="1" speed="10.76" length="8.16" shape="102.18,700.19 102.67,702.88 102.68,704.81 102.10,706.65 100.82,709.07"/>
    </edge>
    <edge id=":A5_6" function="internal">
        <lane id=":A5_6_0" index="0" speed="9.05" length="2.99" shape="102.18,700.19 103.35,702.95"/>
    </edge>
    <edge id=":A5_7" function="internal">
        <lane id=":A5_7_0" index="0" speed="9.05" length="11.39" shape="103.35,702.95 103.40,703.07 105.68,705.23 109.03,706.68 113.43,707.43"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="16.67" length="21.68" shape="57.16,780.03 54.10,785.47 51.88,789.63 49.89,793.90 47.53,799.67"/>
        <lane id=":A6_0_1" index="1" speed="16.67" length="21.68" shape="59.95,781.61 56.92,786.98 54.76,791.00 52.84,795.14 50.51,800.85"/>
    </edge>
    <edge id=":A6_2" function="internal">
        <lane id=":A6_2_0" index="0" speed="8.18" length="6.12" shape="59.95,781.61 57.60,787.25"/>
    </edge>
    <edge id=":A6_9" function="internal">
        <lane id=":A6_9_0" index="0" speed="8.18" length="13.62" shape="57.60,787.25 57.54,787.39 57.65,791.67 60.30,794.46 65.48,795.76"/>
    </edge>
    <edge id=":A6_3" function="internal">
        <lane id=":A6_3_0" index="0" speed="5.78" length="9.16" shape="66.02,789.38 63.39,788.79 61.97,787.55 61.75,785.68 62.74,783.18"/>
    </edge>
    <edge id=":A6_4" function="internal">
        <lane id=":A6_4_0" index="0" speed="11.31" length="22.87" shape="66.02,789.38 59.63,789.58 54.42,791.36 50.38,794.73 47.53,799.67"/>
        <lane id=":A6_4_1" index="1" speed="10.28" length="18.74" shape="65.75,792.57 60.45,792.72 56.14,794.15 52.83,796.86 50.51,800.85"/>
    </edge>
    <edge id=":A6_6" function="internal">
        <lane id=":A6_6_0" index="0" speed="7.81" length="10.49" shape="56.46,803.19 57.72,801.12 59.60,799.72 62.10,798.99 65.21,798.94"/>
        <lane id=":A6_6_1" index="1" speed="9.13" length="14.61" shape="53.48,802.02 55.28,798.99 57.87,796.93 61.27,795.85 65.48,795.76"/>
    </edge>
    <edge id=":A6_8" function="internal">
        <lane id=":A6_8_0" index="0" speed="13.89" length="21.01" shape="53.48,802.02 56.13,795.76 58.57,790.74 60.77,786.65 62.74,783.18"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="13.89" length="27.42" shape="-0.10,920.46 -1.13,925.72 -0.37,931.75 2.18,938.55 6.52,946.12"/>
    </edge>
    <edge id=":A7_1" function="internal">
        <lane id=":A7_1_0" index="0" speed="9.56" length="6.48" shape="2.88,921.64 1.74,927.47 1.93,927.98"/>
    </edge>
    <edge id=":A7_8" function="internal">
        <lane id=":A7_8_0" index="0" speed="9.56" length="17.53" shape="1.93,927.98 3.42,932.05 7.91,935.39 15.21,937.47"/>
    </edge>
    <edge id=":A7_2" function="internal">
        <lane id=":A7_2_0" index="0" speed="6.95" length="12.12" shape="16.27,931.16 12.19,930.10 9.60,928.56 8.48,926.52 8.83,923.99"/>
        <lane id=":A7_2_1" index="1" speed="8.35" length="18.05" shape="15.74,934.31 10.05,932.74 6.51,930.31 5.11,926.99 5.86,922.81"/>
    </edge>
    <edge id=":A7_4" function="internal">
        <lane id=":A7_4_0" index="0" speed="8.19" length="23.46" shape="15.74,934.31 8.01,933.85 3.89,935.67 3.39,939.76 6.52,946.12"/>
    </edge>
    <edge id=":A7_5" function="internal">
        <lane id=":A7_5_0" index="0" speed="5.49" length="9.63" shape="11.86,942.61 10.49,939.89 10.60,938.12 12.17,937.32 15.21,937.47"/>
    </edge>
    <edge id=":A7_6" function="internal">
        <lane id=":A7_6_0" index="0" speed="12.63" length="19.62" shape="11.86,942.61 9.24,937.75 7.86,933.02 7.73,928.43 8.83,923.99"/>
        <lane id=":A7_6_1" index="1" speed="13.56" length="22.68" shape="9.19,944.37 6.21,938.80 4.66,933.35 4.54,928.02 5.86,922.81"/>
    </edge>
    <edge id=":A8_0" function="internal">
        <lane id=":A8_0_0" index="0" speed="6.71" length="6.12" shape="101.97,1074.18 100.38,1074.15 98.97,1073.73 97.75,1072.91 96.73,1071.69"/>
        <lane id=":A8_0_1" index="1" speed="8.27" length="9.62" shape="102.29,1077.36 99.79,1077.32 97.58,1076.65 95.67,1075.36 94.05,1073.44"/>
    </edge>
    <edge id=":A8_2" function="internal">
        <lane id=":A8_2_0" index="0" speed="10.20" length="15.01" shape="91.38,1075.20 94.34,1079.14 97.26,1081.88 100.12,1083.41 102.93,1083.73"/>
        <lane id=":A8_2_1" index="1" speed="9.57" length="13.12" shape="91.38,1075.20 93.58,1077.81 96.19,1079.58 99.20,1080.49 102.61,1080.55"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="16.67" length="20.21" shape="165.49,54.03 159.51,53.40 155.30,53.08 151.08,53.05 145.07,53.33"/>
        <lane id=":B0_0_1" index="1" speed="16.67" length="20.21" shape="165.16,57.21 159.27,56.59 155.22,56.27 151.17,56.25 145.26,56.52"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="8.14" length="4.63" shape="165.16,57.21 160.53,57.44"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="8.14" length="15.84" shape="160.53,57.44 159.47,57.49 156.31,59.77 155.65,64.04 157.51,70.32"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="5.68" length="9.22" shape="160.46,69.06 159.71,66.40 160.14,64.60 161.73,63.66 164.49,63.58"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="11.17" length="21.03" shape="160.46,69.06 157.40,63.37 153.85,59.39 149.80,57.10 145.26,56.52"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.94" length="13.20" shape="145.62,62.91 148.10,63.35 150.42,64.94 152.57,67.68 154.57,71.58"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="16.67" length="19.18" shape="145.62,62.91 151.23,62.65 155.07,62.68 158.91,62.99 164.49,63.58"/>
        <lane id=":B0_6_1" index="1" speed="16.67" length="19.18" shape="145.44,59.72 151.20,59.45 155.15,59.47 159.09,59.79 164.83,60.39"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.97" length="17.92" shape="207.56,158.15 203.30,157.32 199.65,155.31 196.61,152.11 194.17,147.74"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="22.57" shape="207.56,158.15 203.27,157.56 197.98,156.68 191.79,156.23 184.82,156.96"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="22.57" shape="207.56,158.15 203.38,158.05 198.32,158.24 192.35,158.88 185.48,160.09"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.23" length="17.90" shape="207.56,158.15 202.40,158.50 198.51,160.18 195.89,163.17 194.54,167.48"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="7.25" length="10.68" shape="200.88,168.39 201.68,165.20 203.03,162.96 204.94,161.68 207.39,161.35"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="22.17" shape="200.88,168.39 200.71,161.64 198.80,156.08 196.25,151.51 194.17,147.74"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.04" length="4.53" shape="197.71,167.94 197.53,163.41"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.04" length="13.64" shape="197.53,163.41 195.43,160.59 191.41,159.49 185.48,160.09"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="6.54" length="11.59" shape="186.14,163.22 190.15,162.75 192.89,163.30 194.35,164.88 194.54,167.48"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="11.11" length="21.36" shape="186.14,163.22 190.82,162.45 196.73,161.80 202.65,161.38 207.39,161.35"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="8.99" length="20.93" shape="186.14,163.22 191.69,161.18 194.87,157.93 195.70,153.44 194.17,147.74"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="6.12" length="9.06" shape="188.29,150.26 188.95,152.73 188.59,154.67 187.22,156.08 184.82,156.96"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="13.89" length="19.03" shape="191.23,149.00 193.41,154.83 194.54,159.62 194.85,163.72 194.54,167.48"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="11.97" length="8.36" shape="191.23,149.00 194.13,154.18 195.81,155.92"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="11.97" length="13.14" shape="195.81,155.92 197.79,157.96 202.21,160.35 207.39,161.35"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="8.54" length="14.53" shape="178.15,281.16 177.06,285.00 175.07,287.73 172.18,289.37 168.38,289.92"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="24.22" shape="178.15,281.16 177.26,285.68 176.16,291.52 175.55,298.27 176.17,305.51"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="24.22" shape="178.15,281.16 177.75,285.58 177.72,291.20 178.20,297.74 179.30,304.89"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.88" length="21.71" shape="178.15,281.16 178.33,286.43 180.55,290.54 184.81,293.52 191.12,295.35"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="7.37" length="11.64" shape="192.20,289.04 188.53,288.06 186.01,286.57 184.67,284.58 184.48,282.08"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="23.41" shape="191.66,292.19 184.57,291.13 178.20,290.42 172.74,290.04 168.38,289.92"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.85" length="22.54" shape="191.66,292.19 185.11,292.00 180.86,294.05 178.93,298.34 179.30,304.89"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="5.86" length="9.12" shape="185.58,303.64 185.43,300.99 186.21,299.25 187.93,298.42 190.58,298.50"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="16.67" length="22.30" shape="185.58,303.64 184.38,297.52 183.76,292.89 183.78,288.24 184.48,282.08"/>
        <lane id=":B2_8_1" index="1" speed="16.67" length="22.30" shape="182.44,304.26 181.24,297.98 180.61,292.98 180.61,287.96 181.31,281.62"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="10.63" length="2.88" shape="182.44,304.26 181.59,301.52"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="10.63" length="19.09" shape="181.59,301.52 180.49,297.99 177.50,293.51 173.46,290.82 168.38,289.92"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.03" length="15.61" shape="168.38,293.12 170.86,293.90 172.98,296.22 174.75,300.09 176.17,305.51"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="13.89" length="22.87" shape="168.38,293.12 172.57,293.72 177.66,295.18 183.66,296.95 190.58,298.50"/>
        <lane id=":B2_12_1" index="1" speed="13.89" length="22.87" shape="168.38,293.12 172.66,293.23 177.93,293.60 184.11,294.29 191.12,295.35"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="9.74" length="19.17" shape="168.38,293.12 173.42,292.40 177.25,290.25 179.88,286.65 181.31,281.62"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="7.33" length="12.74" shape="223.30,463.44 220.76,463.58 218.67,462.25 217.01,459.45 215.79,455.17"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="11.11" length="22.37" shape="223.30,463.44 218.50,464.00 212.22,463.61 205.98,462.56 201.28,461.14"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="13.89" length="21.49" shape="223.30,463.44 219.14,464.39 214.12,465.56 208.70,467.80 203.36,471.99"/>
        <lane id=":B3_2_1" index="1" speed="13.89" length="21.49" shape="223.30,463.44 219.51,464.74 215.28,466.66 210.66,469.66 205.68,474.19"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="16.67" length="18.60" shape="210.33,478.59 214.02,474.87 216.92,472.68 220.26,471.18 225.25,469.53"/>
        <lane id=":B3_4_1" index="1" speed="16.67" length="18.60" shape="208.01,476.39 212.03,472.33 215.19,469.93 218.83,468.28 224.28,466.49"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="13.37" length="21.95" shape="208.01,476.39 211.01,472.24 212.78,467.42 213.33,461.94 212.65,455.79"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="8.56" length="5.43" shape="208.01,476.39 210.67,472.18 210.64,471.73"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="8.56" length="15.27" shape="210.64,471.73 210.43,468.23 207.30,464.55 201.28,461.14"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.33" length="10.71" shape="199.99,464.07 203.08,465.83 204.67,467.73 204.76,469.79 203.36,471.99"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="24.88" shape="199.99,464.07 204.38,465.72 210.28,467.17 217.11,467.67 224.28,466.49"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="8.14" length="21.56" shape="199.99,464.07 206.66,466.13 211.00,465.44 212.99,461.99 212.65,455.79"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="5.59" length="9.35" shape="206.37,457.04 206.57,459.90 205.79,461.54 204.03,461.95 201.28,461.14"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="11.41" length="15.84" shape="206.37,457.04 206.91,461.62 206.59,465.64 205.40,469.09 203.36,471.99"/>
        <lane id=":B3_12_1" index="1" speed="12.43" length="18.89" shape="209.51,456.42 210.12,461.78 209.68,466.53 208.20,470.67 205.68,474.19"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="9.24" length="3.33" shape="209.51,456.42 210.57,459.58"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.24" length="17.58" shape="210.57,459.58 211.47,462.26 214.59,465.89 218.86,467.29 224.28,466.49"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="11.04" length="15.67" shape="142.80,536.06 138.92,539.79 135.45,542.32 132.39,543.66 129.74,543.81"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.35" length="12.55" shape="142.80,536.06 137.82,542.39 135.93,546.47"/>
        <lane id=":B4_1_1" index="1" speed="12.46" length="4.72" shape="145.12,538.26 142.19,541.95"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.20" length="3.82" shape="145.12,538.26 142.86,541.33"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="13.35" length="14.79" shape="135.93,546.47 134.93,548.63 134.12,554.78 135.41,560.85"/>
        <lane id=":B4_15_1" index="1" speed="12.46" length="19.00" shape="142.19,541.95 140.71,543.83 138.11,549.25 137.34,554.54 138.40,559.69"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="8.20" length="19.86" shape="142.86,541.33 140.87,544.05 140.63,548.18 144.41,550.65 152.21,551.44"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="5.49" length="9.67" shape="152.20,548.24 149.15,547.91 147.73,546.86 147.94,545.11 149.78,542.65"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="23.01" shape="152.20,548.24 147.96,547.81 142.78,546.71 136.69,545.27 129.74,543.81"/>
        <lane id=":B4_5_1" index="1" speed="13.89" length="23.01" shape="152.20,548.24 147.87,548.31 142.49,548.29 136.20,547.92 129.16,546.95"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.79" length="22.20" shape="152.20,548.24 144.51,548.98 139.64,551.14 137.61,554.71 138.40,559.69"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="6.64" length="12.07" shape="144.36,557.38 144.00,554.80 145.18,552.95 147.92,551.83 152.21,551.44"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="10.97" length="18.23" shape="144.36,557.38 143.15,552.69 143.26,548.30 144.69,544.23 147.45,540.45"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="12.39" length="20.52" shape="144.36,557.38 141.83,552.92 138.09,548.75 133.83,545.50 129.74,543.81"/>
        <lane id=":B4_10_1" index="1" speed="11.41" length="17.31" shape="141.38,558.54 139.24,554.71 136.10,551.15 132.55,548.38 129.16,546.95"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="9.21" length="11.08" shape="128.00,553.25 130.27,554.05 132.26,555.59 133.97,557.85 135.41,560.85"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="24.39" shape="128.00,553.25 135.23,553.73 141.92,553.03 147.70,551.99 152.21,551.44"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="13.01" length="22.00" shape="128.58,550.10 132.87,550.07 137.45,548.45 142.31,545.25 147.45,540.45"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="12.19" length="13.90" shape="208.59,711.37 205.98,709.82 203.67,707.56 201.66,704.60 199.95,700.93"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="22.04" shape="208.59,711.37 202.03,709.53 196.15,709.33 191.05,709.81 186.84,709.99"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="7.65" length="2.77" shape="207.32,714.30 204.65,713.57"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" speed="7.65" length="12.38" shape="204.65,713.57 203.17,713.17 199.95,713.77 197.66,716.11 196.30,720.19"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="6.07" length="9.07" shape="199.45,720.76 200.27,718.32 201.64,716.92 203.56,716.56 206.04,717.24"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="13.89" length="19.68" shape="199.45,720.76 200.41,716.89 201.38,712.47 201.51,707.24 199.95,700.93"/>
        <lane id=":B5_4_1" index="1" speed="13.89" length="19.68" shape="199.45,720.76 199.92,717.01 199.82,712.87 198.91,708.02 196.97,702.08"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="8.89" length="19.13" shape="199.45,720.76 199.32,716.47 197.17,713.24 193.01,711.08 186.84,709.99"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="6.79" length="10.69" shape="186.59,713.18 189.86,713.80 192.04,715.09 193.14,717.03 193.15,719.62"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="11.11" length="19.93" shape="186.59,713.18 191.08,713.70 196.46,714.61 201.77,715.82 206.04,717.24"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="8.17" length="19.90" shape="186.59,713.18 192.91,712.93 196.75,711.00 198.10,707.38 196.97,702.08"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="5.75" length="9.17" shape="191.00,704.40 191.62,707.03 191.14,708.84 189.54,709.83 186.84,709.99"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="16.67" length="16.62" shape="191.00,704.40 192.70,708.74 193.63,711.86 193.79,715.06 193.15,719.62"/>
        <lane id=":B5_11_1" index="1" speed="16.67" length="16.62" shape="193.98,703.24 195.86,708.07 196.87,711.55 197.02,715.11 196.30,720.19"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="13.89" length="18.96" shape="193.98,703.24 196.26,708.06 199.04,712.01 202.30,715.06 206.04,717.24"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="7.35" length="10.95" shape="179.75,793.57 178.84,795.88 177.10,797.43 174.51,798.24 171.09,798.29"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="16.67" length="21.44" shape="179.75,793.57 178.60,799.59 177.57,803.95 176.30,808.25 174.40,814.08"/>
        <lane id=":B6_1_1" index="1" speed="16.67" length="21.44" shape="182.90,794.14 181.73,800.23 180.67,804.73 179.36,809.18 177.45,815.08"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="9.29" length="4.47" shape="182.90,794.14 182.73,798.61"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" speed="9.29" length="14.17" shape="182.73,798.61 182.71,799.19 184.16,803.17 187.25,806.10 191.98,807.97"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="8.04" length="13.69" shape="192.73,804.86 189.25,803.49 186.98,801.34 185.91,798.41 186.05,794.71"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="13.89" length="22.45" shape="192.73,804.86 188.70,803.46 183.82,801.45 177.99,799.51 171.09,798.29"/>
        <lane id=":B6_5_1" index="1" speed="13.89" length="22.45" shape="192.73,804.86 188.66,803.96 183.69,803.05 177.76,802.20 170.82,801.48"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="9.82" length="20.58" shape="192.73,804.86 187.62,804.50 183.37,806.08 179.98,809.61 177.45,815.08"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="7.28" length="10.86" shape="183.53,817.07 184.90,813.97 186.64,811.94 188.75,810.98 191.23,811.08"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="13.89" length="22.09" shape="180.49,816.07 182.54,809.42 184.10,803.67 185.24,798.79 186.05,794.71"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="8.96" length="5.07" shape="180.49,816.07 181.36,811.08"/>
    </edge>
    <edge id=":B6_16" function="internal">
        <lane id=":B6_16_0" index="0" speed="8.96" length="16.17" shape="181.36,811.08 181.53,810.13 180.26,805.72 176.69,802.83 170.82,801.48"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="6.06" length="9.07" shape="170.28,807.85 172.78,808.43 174.31,809.66 174.85,811.55 174.40,814.08"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="16.67" length="21.48" shape="170.28,807.85 176.39,808.38 180.84,808.90 185.26,809.71 191.23,811.08"/>
        <lane id=":B6_12_1" index="1" speed="16.67" length="21.48" shape="170.55,804.66 176.73,805.21 181.35,805.75 185.93,806.58 191.98,807.97"/>
    </edge>
    <edge id=":B6_14" function="internal">
        <lane id=":B6_14_0" index="0" speed="9.87" length="20.55" shape="170.55,804.66 176.57,804.47 181.17,802.75 184.32,799.49 186.05,794.71"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="7.86" length="12.09" shape="132.68,941.73 131.14,945.37 129.29,947.85 127.11,949.16 124.62,949.30"/>
    </edge>
    <edge id=":B7_1" function="internal">
        <lane id=":B7_1_0" index="0" speed="13.89" length="21.22" shape="135.73,942.72 133.83,949.29 132.74,954.83 132.33,959.53 132.50,963.54"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="8.87" length="4.57" shape="135.73,942.72 134.93,947.23"/>
    </edge>
    <edge id=":B7_14" function="internal">
        <lane id=":B7_14_0" index="0" speed="8.87" length="17.67" shape="134.93,947.23 134.60,949.06 135.98,953.53 139.87,956.16 146.26,956.92"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="5.90" length="9.10" shape="146.12,950.52 143.51,950.21 141.92,949.14 141.35,947.30 141.81,944.71"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="16.67" length="21.89" shape="146.12,950.52 139.93,950.65 135.32,950.61 130.73,950.21 124.62,949.30"/>
        <lane id=":B7_4_1" index="1" speed="16.67" length="21.89" shape="146.19,953.72 139.90,953.85 135.09,953.79 130.30,953.38 124.09,952.45"/>
    </edge>
    <edge id=":B7_6" function="internal">
        <lane id=":B7_6_0" index="0" speed="8.95" length="19.32" shape="146.19,953.72 139.79,954.45 135.38,956.34 132.95,959.37 132.50,963.54"/>
    </edge>
    <edge id=":B7_7" function="internal">
        <lane id=":B7_7_0" index="0" speed="6.87" length="10.91" shape="138.86,962.81 139.08,960.30 140.38,958.48 142.77,957.35 146.26,956.92"/>
    </edge>
    <edge id=":B7_8" function="internal">
        <lane id=":B7_8_0" index="0" speed="16.67" length="19.30" shape="138.86,962.81 138.48,957.37 138.87,953.61 140.00,949.93 141.81,944.71"/>
        <lane id=":B7_8_1" index="1" speed="16.67" length="19.30" shape="135.68,963.18 135.26,957.32 135.65,953.29 136.84,949.33 138.77,943.72"/>
    </edge>
    <edge id=":B7_10" function="internal">
        <lane id=":B7_10_0" index="0" speed="9.78" length="3.20" shape="135.68,963.18 134.83,960.10"/>
    </edge>
    <edge id=":B7_15" function="internal">
        <lane id=":B7_15_0" index="0" speed="9.78" length="13.89" shape="134.83,960.10 134.57,959.15 132.27,956.02 128.77,953.79 124.09,952.45"/>
    </edge>
    <edge id=":B7_11" function="internal">
        <lane id=":B7_11_0" index="0" speed="8.57" length="12.92" shape="123.56,955.61 127.19,956.62 129.89,958.28 131.66,960.59 132.50,963.54"/>
    </edge>
    <edge id=":B7_12" function="internal">
        <lane id=":B7_12_0" index="0" speed="11.11" length="22.75" shape="123.56,955.61 128.48,956.18 134.88,956.61 141.30,956.88 146.26,956.92"/>
    </edge>
    <edge id=":B7_13" function="internal">
        <lane id=":B7_13_0" index="0" speed="10.26" length="21.27" shape="123.56,955.61 128.54,955.54 132.73,953.53 136.14,949.59 138.77,943.72"/>
    </edge>
    <edge id=":B8_0" function="internal">
        <lane id=":B8_0_0" index="0" speed="6.42" length="9.04" shape="156.67,1068.06 154.18,1068.09 152.30,1067.31 151.05,1065.72 150.42,1063.31"/>
    </edge>
    <edge id=":B8_1" function="internal">
        <lane id=":B8_1_0" index="0" speed="16.67" length="17.78" shape="156.67,1068.06 139.14,1070.43"/>
        <lane id=":B8_1_1" index="1" speed="16.67" length="17.78" shape="157.17,1071.22 139.46,1073.61"/>
    </edge>
    <edge id=":B8_3" function="internal">
        <lane id=":B8_3_0" index="0" speed="16.67" length="18.14" shape="140.10,1079.98 158.17,1077.54"/>
        <lane id=":B8_3_1" index="1" speed="16.67" length="18.14" shape="139.78,1076.79 157.67,1074.38"/>
    </edge>
    <edge id=":B8_5" function="internal">
        <lane id=":B8_5_0" index="0" speed="8.70" length="3.96" shape="139.78,1076.79 143.57,1075.64"/>
    </edge>
    <edge id=":B8_8" function="internal">
        <lane id=":B8_8_0" index="0" speed="8.70" length="13.17" shape="143.57,1075.64 146.08,1073.07 147.30,1069.08 147.24,1063.68"/>
    </edge>
    <edge id=":B8_6" function="internal">
        <lane id=":B8_6_0" index="0" speed="6.54" length="9.22" shape="144.06,1064.04 144.00,1066.62 143.16,1068.55 141.54,1069.82 139.14,1070.43"/>
    </edge>
    <edge id=":B8_7" function="internal">
        <lane id=":B8_7_0" index="0" speed="9.19" length="19.68" shape="144.06,1064.04 145.44,1069.29 148.17,1072.76 152.24,1074.46 157.67,1074.38"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="13.89" length="16.31" shape="308.13,66.98 304.88,68.05 301.52,68.23 297.54,67.86 292.43,67.25"/>
        <lane id=":C0_0_1" index="1" speed="13.89" length="16.31" shape="308.13,66.98 304.87,68.55 301.48,69.84 297.41,70.56 292.10,70.43"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="9.80" length="17.90" shape="308.13,66.98 303.76,69.73 300.92,73.01 299.62,76.82 299.85,81.18"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="7.21" length="9.28" shape="306.10,79.82 306.05,77.76 306.84,75.90 308.46,74.23 310.91,72.75"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="9.64" length="15.97" shape="302.98,80.50 301.55,76.44 299.27,73.41 296.12,71.41 292.10,70.43"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="6.93" length="7.88" shape="291.44,76.80 293.37,77.28 294.90,78.28 296.02,79.81 296.72,81.85"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="16.67" length="19.46" shape="291.44,76.80 297.39,77.21 301.52,76.78 305.48,75.35 310.91,72.75"/>
        <lane id=":C0_6_1" index="1" speed="16.67" length="19.46" shape="291.77,73.61 297.20,73.98 300.96,73.57 304.57,72.24 309.52,69.86"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="7.25" length="9.15" shape="328.91,161.41 326.56,160.96 324.71,159.89 323.38,158.20 322.56,155.88"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.70" shape="328.91,161.41 322.19,161.56 316.77,162.38 312.29,163.25 308.37,163.54"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="9.63" length="2.67" shape="328.75,164.60 326.09,164.82"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="9.63" length="14.63" shape="326.09,164.82 324.13,164.98 320.43,166.63 317.65,169.55 315.79,173.74"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="8.41" length="12.97" shape="318.86,174.63 320.26,171.50 322.34,169.31 325.12,168.08 328.59,167.80"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="18.90" shape="318.86,174.63 320.31,170.99 321.99,166.96 323.03,162.07 322.56,155.88"/>
        <lane id=":C1_4_1" index="1" speed="13.89" length="18.90" shape="318.86,174.63 319.81,171.02 320.39,167.11 320.34,162.43 319.43,156.55"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="8.37" length="18.39" shape="318.86,174.63 319.34,170.05 317.75,166.67 314.09,164.50 308.37,163.54"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="6.11" length="9.21" shape="308.20,166.73 310.81,167.24 312.43,168.43 313.07,170.29 312.72,172.84"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="11.11" length="20.41" shape="308.20,166.73 328.59,167.80"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="8.30" length="18.49" shape="308.20,166.73 314.00,166.37 317.80,164.55 319.61,161.28 319.43,156.55"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="6.01" length="9.08" shape="313.17,157.91 313.36,160.49 312.62,162.29 310.96,163.31 308.37,163.54"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="16.67" length="16.02" shape="313.17,157.91 314.06,162.31 314.32,165.42 313.89,168.51 312.72,172.84"/>
        <lane id=":C1_11_1" index="1" speed="16.67" length="16.02" shape="316.30,157.23 317.28,162.10 317.56,165.54 317.09,168.95 315.79,173.74"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="9.85" length="17.60" shape="316.30,157.23 317.88,161.66 320.46,164.90 324.03,166.94 328.59,167.80"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.77" length="9.02" shape="276.31,297.99 275.32,300.22 273.84,301.67 271.88,302.36 269.45,302.29"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="25.36" shape="276.31,297.99 275.38,305.25 276.10,312.24 277.46,318.35 278.46,323.00"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="10.03" length="6.82" shape="279.39,298.89 278.95,303.93 279.63,305.55"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="10.03" length="15.34" shape="279.63,305.55 280.77,308.25 284.85,311.85 291.20,314.73"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="8.89" length="17.19" shape="292.22,311.70 287.10,309.43 283.76,306.69 282.21,303.47 282.46,299.78"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="24.45" shape="292.22,311.70 288.05,309.79 282.76,307.03 276.50,304.25 269.45,302.29"/>
        <lane id=":C2_4_1" index="1" speed="13.89" length="24.45" shape="292.22,311.70 287.97,310.28 282.48,308.60 276.04,306.91 268.91,305.44"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="8.82" length="23.51" shape="292.22,311.70 285.39,310.39 280.82,311.84 278.51,316.04 278.46,323.00"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="5.75" length="9.18" shape="284.81,322.17 284.82,319.46 285.73,317.82 287.51,317.25 290.18,317.76"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="13.89" length="22.62" shape="284.81,322.17 283.70,315.17 282.63,309.06 282.06,303.91 282.46,299.78"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="11.38" length="9.36" shape="281.63,322.58 280.09,315.78 279.01,313.66"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="11.38" length="13.60" shape="279.01,313.66 277.46,310.65 273.73,307.20 268.91,305.44"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="9.77" length="16.72" shape="267.82,311.75 272.01,313.06 275.17,315.37 277.32,318.68 278.46,323.00"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="16.67" length="23.43" shape="267.82,311.75 274.14,312.95 279.14,314.19 284.07,315.71 290.18,317.76"/>
        <lane id=":C2_11_1" index="1" speed="16.67" length="23.43" shape="268.37,308.60 274.76,309.82 279.93,311.10 285.02,312.66 291.20,314.73"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="9.46" length="18.52" shape="268.37,308.60 273.36,308.75 277.38,307.33 280.41,304.34 282.46,299.78"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="9.09" length="12.75" shape="307.34,443.81 304.22,442.48 301.86,440.54 300.26,437.98 299.43,434.81"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="11.11" length="24.24" shape="307.34,443.81 302.22,443.08 295.28,442.95 288.34,443.37 283.24,444.29"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.65" length="20.95" shape="307.34,443.81 301.47,443.00 297.37,444.51 295.03,448.34 294.45,454.48"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="11.30" shape="300.85,454.21 301.05,450.35 302.06,447.85 303.85,446.69 306.45,446.88"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="16.67" length="19.32" shape="300.85,454.21 299.43,434.81"/>
        <lane id=":C3_4_1" index="1" speed="16.67" length="19.32" shape="297.65,454.35 296.26,435.22"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="8.92" length="21.57" shape="297.65,454.35 296.52,448.29 293.74,444.60 289.32,443.26 283.24,444.29"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="6.01" length="9.08" shape="285.19,450.38 287.75,449.95 289.61,450.51 290.78,452.07 291.26,454.62"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="13.89" length="21.78" shape="285.19,450.38 291.86,448.36 297.59,446.97 302.44,446.41 306.45,446.88"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="9.74" length="3.12" shape="284.22,447.33 287.11,446.15"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="9.74" length="15.43" shape="287.11,446.15 289.87,445.01 293.76,442.22 295.89,438.95 296.26,435.22"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="8.55" length="14.10" shape="293.08,435.63 292.73,438.16 290.97,440.44 287.81,442.48 283.24,444.29"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="13.89" length="19.01" shape="293.08,435.63 293.01,439.35 292.26,443.41 291.46,448.33 291.26,454.62"/>
        <lane id=":C3_11_1" index="1" speed="13.89" length="19.01" shape="293.08,435.63 294.45,454.48"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="10.84" length="18.45" shape="293.08,435.63 294.29,439.20 296.92,442.27 300.97,444.83 306.45,446.88"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="7.20" length="9.01" shape="309.79,546.62 307.54,545.78 305.91,544.44 304.89,542.60 304.47,540.24"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="20.71" shape="309.79,546.62 303.17,545.86 297.74,546.36 293.21,547.27 289.27,547.77"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.63" length="2.40" shape="309.08,549.74 306.68,549.61"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.63" length="15.81" shape="306.68,549.61 304.43,549.49 300.93,551.10 298.56,554.59 297.34,559.94"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.48" length="9.76" shape="300.53,560.27 301.20,557.84 302.61,556.31 304.76,555.69 307.66,555.98"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="20.22" shape="300.53,560.27 301.42,556.45 302.85,552.14 304.10,546.89 304.47,540.24"/>
        <lane id=":C4_4_1" index="1" speed="13.89" length="20.22" shape="300.53,560.27 300.92,556.46 301.25,552.19 301.41,546.98 301.27,540.38"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="8.99" length="19.69" shape="300.53,560.27 300.31,554.78 298.36,550.87 294.68,548.53 289.27,547.77"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="6.99" length="11.44" shape="289.28,550.97 291.75,551.50 293.39,553.12 294.19,555.82 294.16,559.61"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="13.89" length="19.17" shape="289.28,550.97 292.95,551.45 296.86,552.68 301.57,554.30 307.66,555.98"/>
        <lane id=":C4_8_1" index="1" speed="13.89" length="19.17" shape="289.28,550.97 293.05,550.96 297.19,551.11 302.14,551.66 308.37,552.86"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="8.91" length="18.37" shape="289.28,550.97 294.69,550.29 298.50,548.30 300.69,544.99 301.27,540.38"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="6.85" length="10.41" shape="294.88,540.65 294.64,543.75 293.63,545.98 291.83,547.31 289.27,547.77"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="16.67" length="19.24" shape="294.88,540.65 295.07,546.28 295.04,550.14 294.74,554.00 294.16,559.61"/>
        <lane id=":C4_12_1" index="1" speed="16.67" length="19.24" shape="298.08,540.51 298.28,546.28 298.24,550.24 297.94,554.19 297.34,559.94"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="9.81" length="17.45" shape="298.08,540.51 298.88,545.07 300.86,548.65 304.03,551.25 308.37,552.86"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.95" length="9.09" shape="276.07,734.24 275.43,736.78 274.17,738.24 272.28,738.63 269.76,737.93"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="16.44" length="22.79" shape="276.07,734.24 275.51,740.87 275.76,746.34 277.33,751.43 280.78,756.93"/>
        <lane id=":C5_1_1" index="1" speed="15.64" length="22.79" shape="279.25,734.57 278.60,740.84 278.62,745.53 279.97,749.84 283.32,754.98"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="7.96" length="8.83" shape="279.25,734.57 279.25,740.98 280.13,743.23"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="7.96" length="10.18" shape="280.13,743.23 280.82,744.97 283.96,746.54 288.68,745.68"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="6.42" length="11.87" shape="287.55,742.69 284.92,743.07 283.19,741.90 282.36,739.18 282.43,734.90"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="13.89" length="19.65" shape="287.55,742.69 283.83,743.68 279.56,743.87 274.51,743.01 268.48,740.87"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="7.72" length="16.10" shape="287.55,742.69 283.31,744.95 281.19,747.75 281.19,751.10 283.32,754.98"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="6.15" length="9.73" shape="285.86,753.04 284.63,750.74 284.69,748.75 286.04,747.07 288.68,745.68"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="11.11" length="18.73" shape="285.86,753.04 283.97,749.23 282.81,744.35 282.32,739.28 282.43,734.90"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="13.89" length="21.42" shape="285.86,753.04 283.15,750.02 279.47,746.96 274.64,743.89 268.48,740.87"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="13.89" length="19.07" shape="267.21,743.80 270.46,745.64 273.56,748.30 276.88,752.00 280.78,756.93"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="11.11" length="21.81" shape="267.21,743.80 271.84,745.18 277.91,746.15 283.99,746.41 288.68,745.68"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="8.89" length="21.94" shape="267.21,743.80 273.29,745.48 277.86,744.55 280.91,741.03 282.43,734.90"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="10.28" length="18.88" shape="362.01,837.76 357.75,838.61 353.63,837.80 349.63,835.34 345.77,831.22"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="13.89" length="24.80" shape="362.01,837.76 354.95,839.78 348.13,840.61 342.15,840.55 337.59,839.87"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="11.60" length="3.40" shape="363.17,840.74 360.17,842.35"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="11.60" length="16.04" shape="360.17,842.35 358.80,843.09 355.50,846.33 353.27,850.47 352.10,855.49"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="10.04" length="14.40" shape="358.45,856.24 359.29,851.43 360.55,847.75 362.23,845.18 364.33,843.72"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="13.89" length="28.69" shape="358.45,856.24 357.39,848.69 353.69,841.49 349.20,835.40 345.77,831.22"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="11.20" length="26.13" shape="355.28,855.87 354.67,850.59 351.52,846.17 345.83,842.60 337.59,839.87"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="9.76" length="19.62" shape="336.09,846.09 343.33,848.19 348.41,850.45 351.33,852.89 352.10,855.49"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="13.89" length="28.63" shape="336.09,846.09 343.95,846.97 352.11,846.47 359.32,845.19 364.33,843.72"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="7.33" length="4.21" shape="336.84,842.98 341.05,842.90"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="7.33" length="15.54" shape="341.05,842.90 342.30,842.87 346.17,840.27 347.61,836.07 345.77,831.22"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="5.46" length="10.14" shape="340.69,835.11 342.44,837.94 342.51,839.68 340.89,840.33 337.59,839.87"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="13.89" length="23.71" shape="340.69,835.11 345.12,840.94 348.89,846.42 351.41,851.33 352.10,855.49"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="11.83" length="25.28" shape="343.23,833.16 348.71,839.24 354.05,843.03 359.25,844.52 364.33,843.72"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="7.80" length="12.03" shape="342.14,941.00 341.31,943.36 339.46,945.07 336.57,946.13 332.66,946.55"/>
    </edge>
    <edge id=":C7_1" function="internal">
        <lane id=":C7_1_0" index="0" speed="13.89" length="19.94" shape="342.14,941.00 341.24,944.87 340.01,949.28 339.37,954.56 340.23,961.08"/>
        <lane id=":C7_1_1" index="1" speed="13.89" length="19.94" shape="342.14,941.00 341.73,944.79 341.59,949.00 342.02,954.02 343.32,960.26"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="9.36" length="18.90" shape="342.14,941.00 342.27,946.14 343.98,950.10 347.27,952.88 352.15,954.48"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="6.65" length="9.03" shape="353.28,948.18 350.95,947.41 349.37,946.09 348.56,944.20 348.50,941.74"/>
    </edge>
    <edge id=":C7_5" function="internal">
        <lane id=":C7_5_0" index="0" speed="16.67" length="20.43" shape="353.28,948.18 347.31,947.15 343.03,946.62 338.71,946.47 332.66,946.55"/>
        <lane id=":C7_5_1" index="1" speed="16.67" length="20.43" shape="352.72,951.33 346.85,950.31 342.78,949.80 338.68,949.66 332.73,949.75"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" speed="7.60" length="5.57" shape="352.72,951.33 347.50,951.06 347.18,951.20"/>
    </edge>
    <edge id=":C7_15" function="internal">
        <lane id=":C7_15_0" index="0" speed="7.60" length="11.37" shape="347.18,951.20 344.20,952.46 342.81,955.53 343.32,960.26"/>
    </edge>
    <edge id=":C7_8" function="internal">
        <lane id=":C7_8_0" index="0" speed="5.97" length="9.89" shape="346.42,959.45 346.15,956.78 347.02,955.06 349.02,954.29 352.15,954.48"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" speed="13.89" length="18.09" shape="346.42,959.45 346.06,955.89 346.59,952.10 347.56,947.56 348.50,941.74"/>
        <lane id=":C7_9_1" index="1" speed="13.89" length="18.09" shape="346.42,959.45 345.56,955.85 345.00,951.97 344.87,947.31 345.32,941.37"/>
    </edge>
    <edge id=":C7_11" function="internal">
        <lane id=":C7_11_0" index="0" speed="9.91" length="18.29" shape="346.42,959.45 344.58,955.12 341.68,952.06 337.73,950.27 332.73,949.75"/>
    </edge>
    <edge id=":C7_12" function="internal">
        <lane id=":C7_12_0" index="0" speed="8.09" length="11.90" shape="332.79,952.95 335.23,953.41 337.28,954.93 338.95,957.48 340.23,961.08"/>
    </edge>
    <edge id=":C7_13" function="internal">
        <lane id=":C7_13_0" index="0" speed="11.11" length="19.44" shape="332.79,952.95 337.24,953.02 342.50,953.34 347.75,953.85 352.15,954.48"/>
    </edge>
    <edge id=":C7_14" function="internal">
        <lane id=":C7_14_0" index="0" speed="9.65" length="4.86" shape="332.79,952.95 337.59,952.17"/>
    </edge>
    <edge id=":C7_16" function="internal">
        <lane id=":C7_16_0" index="0" speed="9.65" length="14.05" shape="337.59,952.17 337.78,952.14 341.53,949.94 344.04,946.35 345.32,941.37"/>
    </edge>
    <edge id=":C8_0" function="internal">
        <lane id=":C8_0_0" index="0" speed="11.11" length="15.45" shape="372.18,1041.70 369.39,1039.22 367.30,1035.97 365.76,1032.31 364.64,1028.59"/>
    </edge>
    <edge id=":C8_1" function="internal">
        <lane id=":C8_1_0" index="0" speed="13.89" length="18.56" shape="372.18,1041.70 368.88,1039.60 365.06,1037.67 360.32,1036.50 354.23,1036.71"/>
        <lane id=":C8_1_1" index="1" speed="13.89" length="18.56" shape="372.18,1041.70 368.88,1040.11 365.11,1039.28 360.51,1039.20 354.73,1039.87"/>
    </edge>
    <edge id=":C8_3" function="internal">
        <lane id=":C8_3_0" index="0" speed="13.10" length="14.78" shape="355.73,1046.19 359.73,1045.42 362.61,1044.99 365.33,1045.39 368.82,1047.14"/>
        <lane id=":C8_3_1" index="1" speed="14.13" length="14.78" shape="355.23,1043.03 359.89,1042.17 363.26,1041.76 366.43,1042.33 370.50,1044.42"/>
    </edge>
    <edge id=":C8_5" function="internal">
        <lane id=":C8_5_0" index="0" speed="9.11" length="20.13" shape="355.23,1043.03 360.58,1041.37 363.93,1038.41 365.28,1034.15 364.64,1028.59"/>
    </edge>
    <edge id=":C8_6" function="internal">
        <lane id=":C8_6_0" index="0" speed="6.30" length="9.04" shape="358.45,1030.22 358.74,1032.72 358.13,1034.63 356.63,1035.96 354.23,1036.71"/>
    </edge>
    <edge id=":C8_7" function="internal">
        <lane id=":C8_7_0" index="0" speed="15.26" length="19.47" shape="358.45,1030.22 359.95,1036.18 361.42,1040.33 364.00,1043.65 368.82,1047.14"/>
        <lane id=":C8_7_1" index="1" speed="14.34" length="19.47" shape="361.55,1029.41 362.84,1034.67 364.07,1038.36 366.28,1041.33 370.50,1044.42"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="13.89" length="25.47" shape="459.92,-4.22 452.70,-3.35 446.21,-0.64 440.75,2.60 436.61,5.06"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="9.85" length="4.68" shape="459.71,-1.03 455.09,-0.29"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="9.85" length="17.32" shape="455.09,-0.29 451.63,2.60 449.34,7.64 448.22,14.83"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.69" length="16.92" shape="451.41,15.04 452.24,9.23 453.87,5.15 456.29,2.79 459.51,2.16"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="8.81" length="24.25" shape="451.41,15.04 450.92,7.79 448.29,3.71 443.52,2.80 436.61,5.06"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="5.68" length="9.23" shape="439.39,10.82 442.02,9.96 443.84,10.31 444.84,11.86 445.02,14.62"/>
        <lane id=":D0_4_1" index="1" speed="7.41" length="16.74" shape="438.00,7.94 442.77,6.38 446.06,7.01 447.88,9.83 448.22,14.83"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="13.89" length="22.47" shape="438.00,7.94 444.46,5.16 450.26,3.30 455.31,2.32 459.51,2.16"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.54" length="9.03" shape="435.44,161.20 434.94,163.62 433.78,165.31 431.97,166.26 429.51,166.49"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="21.19" shape="435.44,161.20 435.51,168.00 436.26,173.60 437.09,178.27 437.36,182.26"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.87" length="5.52" shape="438.64,161.41 438.86,166.64 438.96,166.91"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="8.87" length="11.59" shape="438.96,166.91 440.31,170.52 442.98,173.04 446.87,174.20"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="7.56" length="12.13" shape="447.22,171.02 444.65,170.19 442.89,168.35 441.95,165.49 441.83,161.62"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="18.14" shape="447.22,171.02 443.64,170.15 439.92,168.73 435.43,167.31 429.51,166.49"/>
        <lane id=":D1_4_1" index="1" speed="13.89" length="18.14" shape="447.22,171.02 429.35,169.68"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="8.59" length="17.14" shape="447.22,171.02 443.17,171.35 440.17,173.33 438.24,176.97 437.36,182.26"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="6.40" length="9.04" shape="440.55,182.45 441.05,180.00 442.21,178.34 444.03,177.47 446.53,177.39"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="11.11" length="20.86" shape="440.55,182.45 441.83,161.62"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="9.24" length="7.47" shape="440.55,182.45 440.11,177.09 439.15,175.22"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.24" length="11.92" shape="439.15,175.22 438.10,173.17 434.51,170.71 429.35,169.68"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="7.99" length="14.21" shape="429.19,172.88 432.95,173.63 435.57,175.44 437.04,178.32 437.36,182.26"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="13.89" length="17.85" shape="429.19,172.88 432.75,173.55 436.39,174.86 440.76,176.31 446.53,177.39"/>
        <lane id=":D1_11_1" index="1" speed="13.89" length="17.85" shape="429.19,172.88 446.87,174.20"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="9.28" length="19.24" shape="429.19,172.88 434.43,172.40 438.28,170.36 440.75,166.77 441.83,161.62"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.68" length="11.52" shape="427.81,348.08 427.22,351.97 425.97,354.47 424.07,355.58 421.50,355.30"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="11.11" length="21.07" shape="427.81,348.08 427.69,352.77 427.76,358.61 427.99,364.45 428.39,369.13"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.59" length="19.32" shape="427.81,348.08 428.23,353.76 430.27,357.52 433.91,359.38 439.17,359.32"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.42" length="10.27" shape="438.11,353.01 434.87,353.18 432.61,352.44 431.32,350.80 431.01,348.26"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="16.95" shape="438.11,353.01 432.69,354.17 428.48,355.27 424.94,355.81 421.50,355.30"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="9.23" length="6.84" shape="438.64,356.16 433.62,357.70 432.37,358.70"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="9.23" length="11.84" shape="432.37,358.70 430.25,360.38 428.50,364.19 428.39,369.13"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="7.28" length="11.22" shape="434.74,368.31 434.63,364.72 435.33,362.02 436.84,360.22 439.17,359.32"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="20.43" shape="434.74,368.31 433.58,361.69 432.29,356.44 431.29,352.10 431.01,348.26"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="10.88" length="17.74" shape="431.57,368.72 430.43,363.95 428.38,360.13 425.40,357.24 421.50,355.30"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="9.18" length="12.43" shape="419.46,361.37 423.13,362.90 425.84,364.71 427.60,366.78 428.39,369.13"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="20.23" shape="419.46,361.37 425.80,362.50 430.98,361.84 435.33,360.43 439.17,359.32"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="8.14" length="6.00" shape="420.48,358.34 424.80,358.94 426.29,358.25"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.14" length="11.72" shape="426.29,358.25 427.99,357.46 430.06,353.90 431.01,348.26"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.26" length="9.04" shape="454.69,478.15 452.18,478.41 450.28,477.78 448.99,476.25 448.32,473.82"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="18.82" shape="455.47,481.25 449.45,482.46 444.61,482.78 440.57,482.40 436.90,481.54"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="10.38" length="19.46" shape="455.47,481.25 450.18,483.22 446.37,486.06 444.03,489.78 443.17,494.37"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="7.96" length="11.10" shape="449.57,494.53 450.09,492.13 451.50,490.16 453.82,488.60 457.04,487.46"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="16.67" length="20.54" shape="449.57,494.53 449.66,488.47 449.52,484.15 449.09,479.83 448.32,473.82"/>
        <lane id=":D3_4_1" index="1" speed="16.67" length="20.54" shape="446.37,494.45 446.46,488.47 446.33,484.31 445.91,480.17 445.14,474.23"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="9.77" length="2.41" shape="446.37,494.45 446.11,492.06"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="9.77" length="14.99" shape="446.11,492.06 445.87,489.86 444.13,486.18 441.14,483.41 436.90,481.54"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="8.56" length="13.16" shape="436.01,484.61 439.21,486.02 441.48,488.12 442.80,490.91 443.17,494.37"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="13.89" length="21.05" shape="436.01,484.61 439.96,485.99 444.69,487.48 450.34,488.25 457.04,487.46"/>
        <lane id=":D3_8_1" index="1" speed="13.89" length="21.05" shape="436.01,484.61 439.84,485.51 444.30,485.93 449.68,485.63 456.26,484.35"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="7.83" length="17.79" shape="436.01,484.61 440.66,485.15 443.73,483.60 445.23,479.96 445.14,474.23"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="6.26" length="10.89" shape="441.97,474.64 442.07,478.33 441.26,480.71 439.54,481.78 436.90,481.54"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="11.11" length="19.78" shape="441.97,474.64 442.45,479.11 442.86,484.49 443.13,489.88 443.17,494.37"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="9.08" length="20.29" shape="441.97,474.64 443.49,480.09 446.37,483.52 450.63,484.95 456.26,484.35"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.38" length="9.95" shape="441.31,570.21 440.82,572.82 439.52,574.47 437.39,575.15 434.45,574.87"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="20.91" shape="441.31,570.21 440.71,574.13 439.46,578.63 438.11,584.06 437.20,590.78"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="20.91" shape="441.31,570.21 440.39,591.00"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.05" length="20.50" shape="441.31,570.21 441.99,575.91 444.36,579.75 448.41,581.74 454.14,581.87"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="6.22" length="9.05" shape="453.37,575.51 450.84,575.46 449.05,574.58 448.01,572.88 447.71,570.37"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="16.67" length="19.66" shape="453.37,575.51 447.75,576.19 443.85,576.41 439.98,576.02 434.45,574.87"/>
        <lane id=":D4_5_1" index="1" speed="16.67" length="19.66" shape="453.76,578.69 447.81,579.40 443.68,579.62 439.59,579.21 433.74,577.99"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="10.11" length="5.73" shape="453.76,578.69 448.18,580.03"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="10.11" length="14.21" shape="448.18,580.03 444.10,582.53 441.50,586.19 440.39,591.00"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="7.64" length="10.99" shape="446.78,591.43 447.40,588.97 448.90,587.09 451.28,585.78 454.53,585.04"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="16.67" length="21.01" shape="446.78,591.43 447.71,570.37"/>
        <lane id=":D4_9_1" index="1" speed="16.67" length="21.01" shape="443.59,591.21 444.51,570.29"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="9.55" length="18.22" shape="443.59,591.21 443.25,586.33 441.49,582.50 438.32,579.72 433.74,577.99"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="6.88" length="9.02" shape="432.33,584.24 434.60,585.09 436.16,586.47 437.03,588.36 437.20,590.78"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="16.67" length="21.84" shape="432.33,584.24 438.51,585.46 443.36,585.92 448.24,585.74 454.53,585.04"/>
        <lane id=":D4_13_1" index="1" speed="16.67" length="21.84" shape="433.04,581.12 439.05,582.33 443.52,582.77 448.03,582.57 454.14,581.87"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="8.56" length="4.70" shape="433.04,581.12 437.73,581.38"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="8.56" length="14.19" shape="437.73,581.38 437.93,581.39 441.48,579.67 443.67,575.97 444.51,570.29"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="9.82" length="14.74" shape="431.32,677.71 430.70,682.74 429.57,686.58 427.96,689.23 425.85,690.71"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="20.08" shape="431.32,677.71 431.38,684.33 432.16,689.55 433.01,693.82 433.29,697.64"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="9.16" length="5.18" shape="434.51,677.93 434.90,683.10"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="9.16" length="14.67" shape="434.90,683.10 434.93,683.40 437.01,687.32 440.77,689.67 446.20,690.47"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="6.37" length="9.04" shape="446.22,684.07 443.75,683.71 442.04,682.64 441.09,680.85 440.90,678.36"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="13.89" length="20.77" shape="446.21,687.27 439.47,687.55 434.04,688.32 429.60,689.43 425.85,690.71"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="9.27" length="18.64" shape="446.21,687.27 440.77,687.91 436.81,689.85 434.32,693.09 433.29,697.64"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="7.30" length="11.19" shape="439.68,697.99 440.25,694.70 441.52,692.34 443.51,690.93 446.20,690.47"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="16.67" length="19.69" shape="439.68,697.99 440.90,678.36"/>
        <lane id=":D5_7_1" index="1" speed="16.67" length="19.69" shape="436.49,697.82 437.71,678.15"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="7.57" length="6.00" shape="436.49,697.82 436.06,693.12 435.32,692.07"/>
    </edge>
    <edge id=":D5_14" function="internal">
        <lane id=":D5_14_0" index="0" speed="7.57" length="10.58" shape="435.32,692.07 434.14,690.37 430.74,689.57 425.85,690.71"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="5.93" length="9.63" shape="426.98,693.71 429.87,693.01 431.89,693.44 433.03,694.98 433.29,697.64"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="11.11" length="19.56" shape="426.98,693.71 431.25,692.46 436.47,691.42 441.75,690.72 446.20,690.47"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="11.38" length="20.06" shape="426.98,693.71 431.37,691.33 434.63,687.95 436.74,683.55 437.71,678.15"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="9.98" length="15.29" shape="427.27,807.46 426.46,809.93 424.30,812.30 420.81,814.58 415.97,816.77"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="23.24" shape="427.27,807.46 426.66,811.82 425.67,817.27 424.97,823.66 425.20,830.79"/>
        <lane id=":D6_1_1" index="1" speed="13.89" length="23.24" shape="427.27,807.46 427.15,811.75 427.26,817.08 427.65,823.32 428.38,830.39"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="10.43" length="21.54" shape="427.27,807.46 427.89,812.44 430.35,816.46 434.66,819.54 440.81,821.67"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="8.07" length="12.53" shape="442.27,815.44 438.39,814.18 435.66,812.49 434.08,810.37 433.66,807.81"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="16.67" length="25.85" shape="442.27,815.44 435.36,814.18 428.96,813.89 422.64,814.71 415.97,816.77"/>
        <lane id=":D6_5_1" index="1" speed="16.67" length="25.85" shape="441.54,818.55 434.93,817.27 429.18,816.94 423.51,817.72 417.13,819.75"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="8.86" length="22.40" shape="441.54,818.55 435.07,817.97 430.71,819.75 428.49,823.89 428.38,830.39"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="5.88" length="9.11" shape="434.73,829.60 434.77,826.96 435.68,825.27 437.45,824.55 440.08,824.79"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="16.67" length="22.15" shape="434.73,829.60 433.97,823.41 433.53,818.73 433.42,814.03 433.66,807.81"/>
        <lane id=":D6_9_1" index="1" speed="16.67" length="22.15" shape="431.56,829.99 430.79,823.72 430.34,818.84 430.23,813.95 430.46,807.64"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="8.97" length="2.67" shape="431.56,829.99 430.90,827.41"/>
    </edge>
    <edge id=":D6_16" function="internal">
        <lane id=":D6_16_0" index="0" speed="8.97" length="18.86" shape="430.90,827.41 429.95,823.68 427.01,819.87 422.73,818.56 417.13,819.75"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="6.97" length="12.51" shape="418.29,822.74 420.84,822.42 422.84,823.65 424.29,826.44 425.20,830.79"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="13.89" length="22.49" shape="418.29,822.74 422.29,821.97 427.28,822.23 433.23,823.25 440.08,824.79"/>
        <lane id=":D6_13_1" index="1" speed="13.89" length="22.49" shape="418.29,822.74 422.40,821.48 427.65,820.67 433.84,820.62 440.81,821.67"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="11.51" length="20.58" shape="418.29,822.74 423.40,820.10 427.13,816.71 429.48,812.55 430.46,807.64"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="10.93" length="17.13" shape="457.06,971.90 454.83,970.25 453.01,967.17 451.58,962.66 450.55,956.71"/>
    </edge>
    <edge id=":D7_1" function="internal">
        <lane id=":D7_1_0" index="0" speed="13.89" length="22.98" shape="457.06,971.90 453.14,969.99 448.33,967.40 442.54,964.82 435.71,962.93"/>
        <lane id=":D7_1_1" index="1" speed="13.89" length="22.98" shape="457.06,971.90 453.05,970.48 448.04,968.98 442.06,967.48 435.14,966.08"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="7.39" length="17.08" shape="457.06,971.90 452.04,970.69 448.79,971.61 447.34,974.64 447.67,979.80"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="5.63" length="9.28" shape="450.81,979.18 450.63,976.38 451.42,974.73 453.18,974.23 455.92,974.89"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" speed="13.89" length="22.35" shape="450.81,979.18 447.37,957.10"/>
    </edge>
    <edge id=":D7_6" function="internal">
        <lane id=":D7_6_0" index="0" speed="11.50" length="3.65" shape="450.81,979.18 449.56,975.75"/>
    </edge>
    <edge id=":D7_13" function="internal">
        <lane id=":D7_13_0" index="0" speed="11.50" length="18.15" shape="449.56,975.75 449.04,974.36 445.84,970.57 441.21,967.81 435.14,966.08"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" speed="10.48" length="17.95" shape="434.58,969.23 439.68,970.66 443.56,972.89 446.23,975.94 447.67,979.80"/>
    </edge>
    <edge id=":D7_8" function="internal">
        <lane id=":D7_8_0" index="0" speed="11.11" length="22.09" shape="434.58,969.23 439.33,970.23 445.34,971.72 451.31,973.37 455.92,974.89"/>
    </edge>
    <edge id=":D7_9" function="internal">
        <lane id=":D7_9_0" index="0" speed="8.90" length="21.88" shape="434.58,969.23 440.86,969.45 445.09,967.51 447.26,963.39 447.37,957.10"/>
    </edge>
    <edge id=":D7_10" function="internal">
        <lane id=":D7_10_0" index="0" speed="5.95" length="9.09" shape="441.02,957.89 440.97,960.50 440.07,962.21 438.32,963.02 435.71,962.93"/>
    </edge>
    <edge id=":D7_11" function="internal">
        <lane id=":D7_11_0" index="0" speed="13.89" length="22.58" shape="444.20,957.50 447.67,979.80"/>
    </edge>
    <edge id=":D7_12" function="internal">
        <lane id=":D7_12_0" index="0" speed="12.35" length="7.26" shape="444.20,957.50 445.56,963.66 445.97,964.51"/>
    </edge>
    <edge id=":D7_14" function="internal">
        <lane id=":D7_14_0" index="0" speed="12.35" length="14.81" shape="445.97,964.51 447.97,968.62 451.42,972.36 455.92,974.89"/>
    </edge>
    <edge id=":D8_0" function="internal">
        <lane id=":D8_0_0" index="0" speed="6.68" length="9.74" shape="480.46,1100.35 477.97,1100.48 476.02,1099.66 474.59,1097.90 473.70,1095.18"/>
    </edge>
    <edge id=":D8_1" function="internal">
        <lane id=":D8_1_0" index="0" speed="13.64" length="16.75" shape="481.14,1103.48 475.97,1103.92 471.96,1103.02 468.64,1101.30 465.52,1099.30"/>
    </edge>
    <edge id=":D8_2" function="internal">
        <lane id=":D8_2_0" index="0" speed="13.89" length="20.40" shape="462.16,1104.74 468.09,1107.37 473.31,1108.02 477.88,1107.49 481.83,1106.60"/>
    </edge>
    <edge id=":D8_3" function="internal">
        <lane id=":D8_3_0" index="0" speed="7.40" length="5.96" shape="463.84,1102.02 469.24,1104.55"/>
    </edge>
    <edge id=":D8_6" function="internal">
        <lane id=":D8_6_0" index="0" speed="7.40" length="12.88" shape="469.24,1104.55 472.68,1104.25 474.17,1101.13 473.70,1095.18"/>
    </edge>
    <edge id=":D8_4" function="internal">
        <lane id=":D8_4_0" index="0" speed="5.49" length="9.63" shape="470.56,1095.80 470.80,1098.84 470.04,1100.44 468.28,1100.59 465.52,1099.30"/>
    </edge>
    <edge id=":D8_5" function="internal">
        <lane id=":D8_5_0" index="0" speed="8.81" length="17.70" shape="470.56,1095.80 472.20,1101.25 474.63,1104.86 477.84,1106.65 481.83,1106.60"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="16.67" length="26.25" shape="635.08,14.80 629.04,11.12 623.17,8.29 617.00,6.37 610.06,5.40"/>
        <lane id=":E0_0_1" index="1" speed="16.67" length="26.25" shape="633.33,17.48 627.53,13.88 622.19,11.23 616.56,9.48 609.86,8.59"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="8.81" length="23.86" shape="633.33,17.48 626.91,14.44 622.09,14.72 618.88,18.32 617.28,25.24"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="5.71" length="9.20" shape="623.65,25.84 624.27,23.17 625.51,21.78 627.36,21.67 629.84,22.84"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="9.90" length="2.92" shape="620.46,25.54 620.42,22.62"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="9.90" length="19.88" shape="620.42,22.62 620.37,18.42 618.57,13.22 615.06,9.94 609.86,8.59"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="8.19" length="15.27" shape="609.65,11.79 612.04,12.74 613.58,15.26 614.26,19.32 614.09,24.94"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="13.89" length="23.43" shape="609.65,11.79 613.73,12.88 618.47,15.39 623.85,18.86 629.84,22.84"/>
        <lane id=":E0_6_1" index="1" speed="13.89" length="23.43" shape="609.65,11.79 614.01,12.46 619.35,14.05 625.33,16.60 631.59,20.16"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="8.53" length="16.48" shape="600.15,173.92 599.20,179.83 597.63,183.95 595.43,186.28 592.61,186.84"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="16.67" length="26.04" shape="600.15,173.92 599.48,180.74 598.74,186.77 597.78,192.76 596.43,199.47"/>
        <lane id=":E1_1_1" index="1" speed="16.67" length="26.04" shape="603.34,174.22 602.65,181.10 601.90,187.26 600.92,193.38 599.56,200.16"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="7.46" length="2.65" shape="603.34,174.22 603.81,176.82"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="7.46" length="17.09" shape="603.81,176.82 604.28,179.35 607.58,182.21 612.20,182.50 617.10,179.95"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="5.47" length="9.81" shape="615.00,177.53 612.40,179.32 610.66,179.47 609.76,177.97 609.71,174.81"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="11.11" length="24.90" shape="615.00,177.53 609.09,182.02 603.39,185.07 597.90,186.68 592.61,186.84"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="13.89" length="27.76" shape="615.00,177.53 611.29,181.07 606.66,186.41 602.34,192.96 599.56,200.16"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="16.67" length="23.94" shape="605.81,201.53 607.74,195.33 610.47,190.74 614.22,186.75 619.19,182.36"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="16.67" length="26.82" shape="605.81,201.53 607.19,194.63 608.21,188.24 609.01,181.81 609.71,174.81"/>
        <lane id=":E1_8_1" index="1" speed="16.67" length="26.82" shape="602.68,200.84 604.05,194.01 605.05,187.75 605.83,181.45 606.52,174.51"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="9.10" length="5.47" shape="602.68,200.84 603.08,195.38"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.10" length="14.72" shape="603.08,195.38 603.09,195.24 601.55,191.04 598.05,188.24 592.61,186.84"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="6.29" length="9.04" shape="591.92,193.20 594.36,193.83 595.92,195.08 596.61,196.96 596.43,199.47"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="16.67" length="30.16" shape="591.92,193.20 598.55,193.06 605.31,191.20 612.19,187.64 619.19,182.36"/>
        <lane id=":E1_12_1" index="1" speed="16.55" length="27.53" shape="592.27,190.02 598.23,189.87 604.35,188.14 610.64,184.83 617.10,179.95"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" speed="10.19" length="23.95" shape="592.27,190.02 597.91,189.57 602.17,186.83 605.04,181.81 606.52,174.51"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="9.80" length="15.44" shape="569.75,321.24 568.35,325.71 566.35,329.07 563.74,331.33 560.54,332.47"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="16.67" length="21.76" shape="569.75,321.24 568.33,327.43 567.44,332.26 567.30,337.11 568.12,343.34"/>
        <lane id=":E2_1_1" index="1" speed="16.67" length="21.76" shape="572.87,321.92 571.46,327.92 570.58,332.31 570.44,336.72 571.26,342.75"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="8.16" length="6.39" shape="572.87,321.92 572.34,328.29"/>
    </edge>
    <edge id=":E2_14" function="internal">
        <lane id=":E2_14_0" index="0" speed="8.16" length="16.31" shape="572.34,328.29 572.31,328.64 574.24,332.22 578.67,332.65 585.60,329.94"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="5.52" length="9.51" shape="584.12,327.11 581.34,328.16 579.58,327.88 578.84,326.25 579.13,323.29"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="24.45" shape="584.12,327.11 579.95,328.69 574.37,330.04 567.76,331.26 560.54,332.47"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="24.45" shape="584.12,327.11 580.04,329.18 574.63,331.61 568.21,333.92 561.07,335.62"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="11.03" length="21.54" shape="584.12,327.11 577.93,330.90 573.72,334.77 571.50,338.72 571.26,342.75"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="9.98" length="17.50" shape="574.41,342.17 574.70,339.22 576.67,336.21 580.30,333.11 585.60,329.94"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="19.75" shape="574.41,342.17 573.98,338.38 574.07,334.14 574.74,329.02 576.00,322.61"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="8.70" length="3.01" shape="574.41,342.17 573.30,339.36"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="8.70" length="13.74" shape="573.30,339.36 572.98,338.56 570.28,336.27 566.31,335.29 561.07,335.62"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="6.55" length="9.03" shape="561.60,338.78 564.07,338.72 565.98,339.46 567.33,341.00 568.12,343.34"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="11.11" length="25.61" shape="561.60,338.78 566.81,337.38 573.79,334.92 580.68,332.19 585.60,329.94"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="11.89" length="23.07" shape="561.60,338.78 566.73,337.06 570.84,333.79 573.93,328.97 576.00,322.61"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="7.93" length="12.48" shape="602.57,442.88 598.42,442.75 595.31,441.90 593.25,440.32 592.23,438.03"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="16.67" length="22.92" shape="602.57,442.88 596.14,443.30 591.01,443.94 585.93,444.95 579.67,446.48"/>
        <lane id=":E3_1_1" index="1" speed="16.67" length="22.92" shape="602.73,446.08 596.40,446.48 591.48,447.09 586.62,448.06 580.46,449.58"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.64" length="20.68" shape="602.73,446.08 597.55,447.18 593.91,449.90 591.79,454.25 591.20,460.23"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="7.83" length="13.29" shape="597.60,460.06 597.83,455.44 598.78,452.11 600.47,450.05 602.88,449.27"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="13.89" length="22.76" shape="597.60,460.06 596.78,453.09 595.16,447.14 593.42,442.14 592.23,438.03"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="8.97" length="5.10" shape="594.40,460.14 593.54,455.11"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" speed="8.97" length="16.06" shape="593.54,455.11 593.39,454.23 590.73,450.50 586.42,448.95 580.46,449.58"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="6.08" length="9.06" shape="582.03,455.78 584.58,455.51 586.43,456.18 587.57,457.78 588.00,460.31"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="13.89" length="21.94" shape="581.24,452.68 588.01,451.15 593.83,450.15 598.76,449.56 602.88,449.27"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="9.76" length="20.56" shape="581.24,452.68 586.84,450.52 590.54,447.36 592.33,443.20 592.23,438.03"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="7.20" length="10.74" shape="585.94,439.20 585.93,441.69 584.88,443.74 582.79,445.33 579.67,446.48"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="16.67" length="21.50" shape="585.94,439.20 587.00,445.24 587.56,449.69 587.83,454.18 588.00,460.31"/>
        <lane id=":E3_11_1" index="1" speed="16.67" length="21.50" shape="589.08,438.62 590.15,444.73 590.73,449.36 591.02,454.01 591.20,460.23"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="9.75" length="6.34" shape="589.08,438.62 590.73,443.49 591.50,444.41"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="9.75" length="13.00" shape="591.50,444.41 593.58,446.90 597.63,448.82 602.88,449.27"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.70" length="10.59" shape="606.11,559.89 603.51,559.81 601.63,558.67 600.46,556.47 600.00,553.21"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="20.90" shape="606.11,559.89 602.14,559.99 597.49,559.56 591.90,559.22 585.13,559.57"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="20.90" shape="606.11,559.89 585.52,562.74"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.12" length="20.07" shape="606.11,559.89 600.78,561.52 597.42,564.45 596.02,568.69 596.59,574.23"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.31" length="9.04" shape="602.80,572.67 602.54,570.18 603.17,568.27 604.68,566.95 607.09,566.21"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="16.67" length="20.09" shape="602.80,572.67 601.39,566.99 600.60,563.05 600.21,559.06 600.00,553.21"/>
        <lane id=":E4_5_1" index="1" speed="16.67" length="20.09" shape="599.69,573.45 598.25,567.62 597.43,563.48 597.02,559.29 596.81,553.29"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="9.80" length="5.42" shape="599.69,573.45 597.73,568.40"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="9.80" length="14.32" shape="597.73,568.40 597.67,568.26 594.64,564.74 590.59,562.91 585.52,562.74"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="7.24" length="10.33" shape="586.29,569.10 588.82,569.21 590.86,570.24 592.42,572.17 593.49,575.01"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="16.67" length="20.95" shape="586.29,569.10 607.09,566.21"/>
        <lane id=":E4_9_1" index="1" speed="16.67" length="20.95" shape="585.90,565.92 606.60,563.05"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="9.43" length="18.65" shape="585.90,565.92 590.78,564.62 594.23,562.08 596.23,558.31 596.81,553.29"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="6.73" length="9.02" shape="590.41,553.46 590.13,555.88 589.16,557.71 587.49,558.94 585.13,559.57"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="16.67" length="21.49" shape="590.41,553.46 590.66,559.68 591.13,564.34 592.02,568.96 593.49,575.01"/>
        <lane id=":E4_13_1" index="1" speed="16.67" length="21.49" shape="593.61,553.37 593.84,559.49 594.28,563.91 595.13,568.29 596.59,574.23"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="8.79" length="4.82" shape="593.61,553.37 594.49,558.11"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" speed="8.79" length="14.22" shape="594.49,558.11 594.53,558.34 597.01,561.61 601.03,563.18 606.60,563.05"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="10.27" length="16.11" shape="636.83,689.60 634.48,688.43 632.36,685.83 630.47,681.81 628.81,676.37"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.89" length="22.49" shape="636.83,689.60 632.71,688.43 627.69,686.75 621.71,685.23 614.73,684.56"/>
        <lane id=":E5_1_1" index="1" speed="13.89" length="22.49" shape="636.83,689.60 632.71,688.93 627.68,688.35 621.70,687.93 614.72,687.76"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="10.13" length="19.20" shape="636.83,689.60 631.88,689.39 627.66,690.74 624.19,693.68 621.46,698.18"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="8.97" length="14.88" shape="624.38,699.49 626.51,695.96 629.19,693.66 632.44,692.59 636.24,692.75"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="13.89" length="22.75" shape="624.38,699.49 625.79,695.44 626.72,690.24 626.81,684.09 625.71,677.15"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="8.18" length="5.29" shape="624.38,699.49 625.73,694.38"/>
    </edge>
    <edge id=":E5_14" function="internal">
        <lane id=":E5_14_0" index="0" speed="8.18" length="14.35" shape="625.73,694.38 624.57,690.72 620.90,688.51 614.72,687.76"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="5.79" length="9.15" shape="614.71,690.96 617.37,691.34 618.89,692.45 619.28,694.30 618.53,696.88"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="11.11" length="21.62" shape="614.71,690.96 619.49,691.12 625.51,691.51 631.51,692.08 636.24,692.75"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="8.97" length="21.54" shape="614.71,690.96 620.82,690.12 624.70,687.53 626.32,683.21 625.71,677.15"/>
    </edge>
    <edge id=":E5_10" function="internal">
        <lane id=":E5_10_0" index="0" speed="6.08" length="9.21" shape="619.50,678.71 619.75,681.28 619.04,683.11 617.37,684.20 614.73,684.56"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="16.14" length="19.87" shape="619.50,678.71 620.80,684.10 621.24,687.99 620.56,691.78 618.53,696.88"/>
        <lane id=":E5_11_1" index="1" speed="16.67" length="19.87" shape="622.60,677.93 624.02,683.90 624.47,688.27 623.70,692.53 621.46,698.18"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="11.76" length="3.79" shape="622.60,677.93 623.88,681.50"/>
    </edge>
    <edge id=":E5_15" function="internal">
        <lane id=":E5_15_0" index="0" speed="11.76" length="17.54" shape="623.88,681.50 624.66,683.67 627.62,688.06 631.48,691.08 636.24,692.75"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="8.33" length="13.21" shape="558.06,832.37 555.94,836.31 553.69,838.95 551.30,840.30 548.78,840.34"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="13.89" length="23.86" shape="560.98,833.67 558.47,840.46 556.98,846.84 556.39,852.45 556.59,856.87"/>
    </edge>
    <edge id=":E6_2" function="internal">
        <lane id=":E6_2_0" index="0" speed="8.13" length="21.53" shape="560.98,833.67 558.88,840.32 559.55,844.65 562.97,846.68 569.16,846.39"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="5.59" length="9.35" shape="567.97,840.11 565.11,840.28 563.48,839.48 563.08,837.72 563.91,834.98"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="16.67" length="20.11" shape="567.97,840.11 562.31,841.21 558.34,841.72 554.39,841.48 548.78,840.34"/>
        <lane id=":E6_4_1" index="1" speed="16.67" length="20.11" shape="568.56,843.25 562.58,844.39 558.28,844.91 553.98,844.65 548.05,843.46"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="9.64" length="7.83" shape="568.56,843.25 562.70,845.07 561.33,846.07"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="9.64" length="12.62" shape="561.33,846.07 558.75,847.95 556.71,851.89 556.59,856.87"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="8.44" length="15.44" shape="559.75,856.39 559.89,852.78 561.50,849.90 564.59,847.78 569.16,846.39"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="11.11" length="21.96" shape="559.75,856.39 559.80,851.60 560.78,845.54 562.29,839.55 563.91,834.98"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="10.71" length="18.63" shape="559.75,856.39 558.42,851.62 556.03,847.87 552.57,845.15 548.05,843.46"/>
    </edge>
    <edge id=":E6_10" function="internal">
        <lane id=":E6_10_0" index="0" speed="9.02" length="13.00" shape="546.60,849.69 550.68,850.95 553.71,852.57 555.68,854.54 556.59,856.87"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="13.89" length="23.10" shape="546.60,849.69 553.54,850.27 559.69,849.25 564.93,847.62 569.16,846.39"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="10.63" length="4.42" shape="547.32,846.57 551.74,846.74"/>
    </edge>
    <edge id=":E6_14" function="internal">
        <lane id=":E6_14_0" index="0" speed="10.63" length="17.67" shape="551.74,846.74 552.23,846.75 556.63,844.88 560.52,840.96 563.91,834.98"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="5.62" length="9.30" shape="589.60,1014.23 587.27,1015.82 585.45,1015.97 584.15,1014.69 583.37,1011.97"/>
    </edge>
    <edge id=":E7_1" function="internal">
        <lane id=":E7_1_0" index="0" speed="10.75" length="16.77" shape="589.60,1014.23 586.12,1016.60 582.34,1017.80 578.27,1017.83 573.90,1016.69"/>
    </edge>
    <edge id=":E7_2" function="internal">
        <lane id=":E7_2_0" index="0" speed="13.89" length="18.01" shape="589.60,1014.23 586.83,1016.68 584.10,1019.46 581.37,1023.12 578.57,1028.26"/>
    </edge>
    <edge id=":E7_3" function="internal">
        <lane id=":E7_3_0" index="0" speed="11.11" length="16.64" shape="581.47,1029.61 583.44,1026.14 585.99,1022.66 588.85,1019.41 591.73,1016.62"/>
    </edge>
    <edge id=":E7_4" function="internal">
        <lane id=":E7_4_0" index="0" speed="11.11" length="3.90" shape="581.47,1029.61 582.68,1025.90"/>
    </edge>
    <edge id=":E7_5" function="internal">
        <lane id=":E7_5_0" index="0" speed="8.55" length="2.93" shape="581.47,1029.61 582.20,1026.77"/>
    </edge>
    <edge id=":E7_12" function="internal">
        <lane id=":E7_12_0" index="0" speed="11.11" length="14.02" shape="582.68,1025.90 582.77,1025.64 583.50,1020.95 583.69,1016.18 583.37,1011.97"/>
    </edge>
    <edge id=":E7_13" function="internal">
        <lane id=":E7_13_0" index="0" speed="8.55" length="14.32" shape="582.20,1026.77 582.49,1025.62 581.57,1022.13 578.71,1019.15 573.90,1016.69"/>
    </edge>
    <edge id=":E7_6" function="internal">
        <lane id=":E7_6_0" index="0" speed="6.36" length="9.04" shape="572.76,1019.67 574.94,1020.89 576.16,1022.50 576.40,1024.51 575.68,1026.90"/>
    </edge>
    <edge id=":E7_7" function="internal">
        <lane id=":E7_7_0" index="0" speed="11.11" length="20.27" shape="572.76,1019.67 578.01,1021.04 582.92,1020.99 587.50,1019.52 591.73,1016.62"/>
    </edge>
    <edge id=":E7_8" function="internal">
        <lane id=":E7_8_0" index="0" speed="7.62" length="17.81" shape="572.76,1019.67 578.11,1020.99 581.66,1020.15 583.42,1017.14 583.37,1011.97"/>
    </edge>
    <edge id=":E7_9" function="internal">
        <lane id=":E7_9_0" index="0" speed="5.95" length="10.29" shape="580.20,1012.45 580.21,1015.36 579.16,1017.04 577.06,1017.48 573.90,1016.69"/>
    </edge>
    <edge id=":E7_10" function="internal">
        <lane id=":E7_10_0" index="0" speed="13.89" length="16.21" shape="580.20,1012.45 580.74,1016.00 580.93,1019.51 580.35,1023.45 578.57,1028.26"/>
    </edge>
    <edge id=":E7_11" function="internal">
        <lane id=":E7_11_0" index="0" speed="7.39" length="17.19" shape="580.20,1012.45 581.65,1017.47 584.05,1019.84 587.41,1019.56 591.73,1016.62"/>
    </edge>
    <edge id=":E8_0" function="internal">
        <lane id=":E8_0_0" index="0" speed="10.95" length="13.78" shape="552.49,1076.50 550.36,1080.50 548.17,1083.50 545.92,1085.50 543.61,1086.51"/>
        <lane id=":E8_0_1" index="1" speed="12.02" length="16.70" shape="555.39,1077.86 552.87,1082.50 550.18,1086.01 547.32,1088.39 544.29,1089.64"/>
    </edge>
    <edge id=":E8_2" function="internal">
        <lane id=":E8_2_0" index="0" speed="8.19" length="19.48" shape="555.39,1077.86 553.45,1083.71 553.86,1087.97 556.62,1090.62 561.73,1091.66"/>
    </edge>
    <edge id=":E8_3" function="internal">
        <lane id=":E8_3_0" index="0" speed="5.82" length="9.14" shape="561.98,1085.27 559.34,1084.80 557.85,1083.63 557.50,1081.77 558.28,1079.21"/>
    </edge>
    <edge id=":E8_4" function="internal">
        <lane id=":E8_4_0" index="0" speed="16.67" length="18.10" shape="561.98,1085.27 556.49,1085.04 552.71,1085.02 548.98,1085.44 543.61,1086.51"/>
        <lane id=":E8_4_1" index="1" speed="16.67" length="18.10" shape="561.85,1088.47 556.61,1088.24 553.00,1088.22 549.42,1088.61 544.29,1089.64"/>
    </edge>
    <edge id=":E8_6" function="internal">
        <lane id=":E8_6_0" index="0" speed="11.11" length="16.82" shape="544.98,1092.77 548.95,1092.11 553.31,1091.74 557.69,1091.60 561.73,1091.66"/>
    </edge>
    <edge id=":E8_7" function="internal">
        <lane id=":E8_7_0" index="0" speed="11.11" length="19.63" shape="544.98,1092.77 548.72,1091.28 552.19,1088.53 555.38,1084.50 558.28,1079.21"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" speed="13.89" length="21.62" shape="728.37,74.03 724.61,72.64 720.44,70.35 715.61,67.26 709.86,63.48"/>
        <lane id=":F0_0_1" index="1" speed="13.89" length="21.62" shape="728.37,74.03 724.34,73.06 719.57,71.69 714.13,69.53 708.12,66.16"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" speed="10.22" length="21.72" shape="728.37,74.03 721.65,73.05 716.30,73.78 712.35,76.22 709.78,80.37"/>
    </edge>
    <edge id=":F0_3" function="internal">
        <lane id=":F0_3_0" index="0" speed="7.82" length="12.32" shape="715.78,82.61 717.13,80.71 719.42,79.68 722.65,79.53 726.83,80.25"/>
    </edge>
    <edge id=":F0_4" function="internal">
        <lane id=":F0_4_0" index="0" speed="9.63" length="17.52" shape="712.78,81.49 713.88,76.83 713.46,72.72 711.54,69.16 708.12,66.16"/>
    </edge>
    <edge id=":F0_5" function="internal">
        <lane id=":F0_5_0" index="0" speed="6.97" length="8.77" shape="704.62,71.53 706.28,73.00 707.20,74.78 707.36,76.86 706.79,79.25"/>
    </edge>
    <edge id=":F0_6" function="internal">
        <lane id=":F0_6_0" index="0" speed="16.67" length="23.48" shape="704.62,71.53 710.26,74.85 715.23,77.03 720.45,78.64 726.83,80.25"/>
        <lane id=":F0_6_1" index="1" speed="16.67" length="23.48" shape="706.37,68.85 711.86,72.11 716.49,74.14 721.37,75.60 727.60,77.14"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="13.89" length="30.78" shape="702.18,91.59 698.53,99.02 693.64,106.50 688.70,112.83 684.90,116.85"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="16.67" length="33.68" shape="702.18,91.59 699.68,99.30 697.47,107.87 695.56,116.53 693.98,124.50"/>
        <lane id=":F1_1_1" index="1" speed="16.67" length="33.68" shape="705.17,92.71 702.70,100.34 700.54,108.73 698.68,117.21 697.13,125.10"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="9.19" length="5.63" shape="705.17,92.71 704.01,98.03 704.05,98.21"/>
    </edge>
    <edge id=":F1_15" function="internal">
        <lane id=":F1_15_0" index="0" speed="9.19" length="14.19" shape="704.05,98.21 704.89,102.38 707.80,105.74 712.75,108.11"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" speed="6.41" length="9.10" shape="714.67,102.01 712.39,100.91 711.05,99.37 710.64,97.39 711.17,94.95"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" speed="13.89" length="34.27" shape="714.67,102.01 709.32,101.83 702.58,104.25 694.44,109.25 684.90,116.85"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" speed="10.94" length="29.86" shape="713.71,105.06 707.27,104.86 702.67,108.57 699.45,115.53 697.13,125.10"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" speed="9.42" length="21.87" shape="703.41,126.30 705.42,117.68 707.65,111.78 710.09,108.59 712.75,108.11"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" speed="16.67" length="32.60" shape="703.41,126.30 704.92,118.57 706.68,110.45 708.74,102.42 711.17,94.95"/>
        <lane id=":F1_8_1" index="1" speed="16.67" length="32.60" shape="700.27,125.70 701.80,117.89 703.61,109.59 705.72,101.38 708.17,93.83"/>
    </edge>
    <edge id=":F1_10" function="internal">
        <lane id=":F1_10_0" index="0" speed="7.97" length="2.62" shape="700.27,125.70 700.04,123.09"/>
    </edge>
    <edge id=":F1_16" function="internal">
        <lane id=":F1_16_0" index="0" speed="7.97" length="21.13" shape="700.04,123.09 699.69,119.32 696.07,115.22 690.70,114.14 684.90,116.85"/>
    </edge>
    <edge id=":F1_11" function="internal">
        <lane id=":F1_11_0" index="0" speed="5.46" length="10.21" shape="689.09,121.68 691.84,119.74 693.57,119.56 694.28,121.15 693.98,124.50"/>
    </edge>
    <edge id=":F1_12" function="internal">
        <lane id=":F1_12_0" index="0" speed="13.89" length="27.87" shape="689.09,121.68 697.24,115.05 703.89,110.57 709.06,108.26 712.75,108.11"/>
    </edge>
    <edge id=":F1_13" function="internal">
        <lane id=":F1_13_0" index="0" speed="16.67" length="34.16" shape="689.09,121.68 695.24,116.06 701.65,109.37 707.30,102.15 711.17,94.95"/>
        <lane id=":F1_13_1" index="1" speed="16.67" length="34.16" shape="687.00,119.26 693.00,113.84 699.10,107.60 704.45,100.83 708.17,93.83"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="10.58" length="12.48" shape="664.82,277.36 663.85,281.18 662.56,284.22 660.94,286.48 658.98,287.97"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="13.89" length="20.29" shape="664.82,277.36 664.45,283.90 665.52,289.07 667.05,293.33 668.06,297.13"/>
    </edge>
    <edge id=":F2_2" function="internal">
        <lane id=":F2_2_0" index="0" speed="8.79" length="3.90" shape="667.96,277.96 667.99,281.71 668.06,281.84"/>
    </edge>
    <edge id=":F2_13" function="internal">
        <lane id=":F2_13_0" index="0" speed="8.79" length="12.59" shape="668.06,281.84 669.63,284.80 672.88,287.25 677.73,289.04"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="6.66" length="9.03" shape="678.54,285.95 676.27,285.00 674.80,283.56 674.13,281.61 674.25,279.16"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" speed="11.11" length="19.91" shape="678.54,285.95 674.06,285.41 668.61,285.62 663.23,286.50 658.98,287.97"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" speed="8.25" length="19.45" shape="678.54,285.95 673.33,285.46 669.85,287.17 668.09,291.06 668.06,297.13"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" speed="5.92" length="9.33" shape="671.24,296.77 671.32,294.12 672.30,292.46 674.17,291.81 676.93,292.14"/>
    </edge>
    <edge id=":F2_7" function="internal">
        <lane id=":F2_7_0" index="0" speed="13.89" length="18.31" shape="671.24,296.77 670.74,293.08 670.32,289.16 670.32,284.48 671.10,278.56"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" speed="8.18" length="9.27" shape="671.24,296.77 669.85,290.84 667.98,288.27"/>
    </edge>
    <edge id=":F2_14" function="internal">
        <lane id=":F2_14_0" index="0" speed="8.18" length="9.80" shape="667.98,288.27 667.35,287.40 663.72,286.45 658.98,287.97"/>
    </edge>
    <edge id=":F2_9" function="internal">
        <lane id=":F2_9_0" index="0" speed="6.71" length="12.39" shape="660.47,290.81 663.37,289.94 665.60,290.70 667.16,293.10 668.06,297.13"/>
    </edge>
    <edge id=":F2_10" function="internal">
        <lane id=":F2_10_0" index="0" speed="13.89" length="17.37" shape="660.47,290.81 663.78,289.75 667.36,289.83 671.61,290.73 676.93,292.14"/>
        <lane id=":F2_10_1" index="1" speed="13.89" length="17.37" shape="660.47,290.81 663.85,289.25 667.61,288.24 672.12,288.07 677.73,289.04"/>
    </edge>
    <edge id=":F2_12" function="internal">
        <lane id=":F2_12_0" index="0" speed="12.20" length="16.77" shape="660.47,290.81 664.59,288.24 667.74,285.34 669.91,282.11 671.10,278.56"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="8.51" length="13.93" shape="697.92,439.50 693.39,438.83 690.05,437.49 687.91,435.49 686.97,432.82"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="16.67" length="19.01" shape="697.92,439.50 692.23,439.11 688.33,438.91 684.43,438.91 678.74,439.14"/>
        <lane id=":F3_1_1" index="1" speed="16.67" length="19.01" shape="697.70,442.70 692.13,442.31 688.30,442.11 684.48,442.11 678.90,442.34"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="9.12" length="20.07" shape="697.70,442.70 692.15,443.12 688.22,445.25 685.94,449.08 685.29,454.62"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" speed="6.32" length="9.04" shape="691.68,454.45 691.98,451.96 693.01,450.23 694.77,449.27 697.28,449.08"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" speed="13.89" length="22.20" shape="691.68,454.45 690.92,447.55 689.44,441.75 687.91,436.89 686.97,432.82"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" speed="8.79" length="2.83" shape="688.48,454.54 688.12,451.72"/>
    </edge>
    <edge id=":F3_14" function="internal">
        <lane id=":F3_14_0" index="0" speed="8.79" length="14.82" shape="688.12,451.72 687.76,449.03 685.92,445.16 682.97,442.93 678.90,442.34"/>
    </edge>
    <edge id=":F3_7" function="internal">
        <lane id=":F3_7_0" index="0" speed="7.47" length="12.44" shape="679.06,445.53 681.69,445.99 683.61,447.66 684.81,450.53 685.29,454.62"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" speed="13.89" length="18.53" shape="679.06,445.53 682.71,445.90 686.57,446.98 691.23,448.23 697.28,449.08"/>
        <lane id=":F3_8_1" index="1" speed="13.89" length="18.53" shape="679.06,445.53 682.75,445.40 686.70,445.39 691.43,445.54 697.49,445.89"/>
    </edge>
    <edge id=":F3_10" function="internal">
        <lane id=":F3_10_0" index="0" speed="8.56" length="17.23" shape="679.06,445.53 683.05,444.57 685.70,442.13 687.01,438.21 686.97,432.82"/>
    </edge>
    <edge id=":F3_11" function="internal">
        <lane id=":F3_11_0" index="0" speed="6.37" length="9.04" shape="683.79,433.19 683.72,435.69 682.86,437.51 681.20,438.66 678.74,439.14"/>
    </edge>
    <edge id=":F3_12" function="internal">
        <lane id=":F3_12_0" index="0" speed="11.11" length="21.49" shape="683.79,433.19 684.25,437.93 684.70,443.89 685.08,449.86 685.29,454.62"/>
    </edge>
    <edge id=":F3_13" function="internal">
        <lane id=":F3_13_0" index="0" speed="10.23" length="20.55" shape="683.79,433.19 685.16,438.44 687.90,442.30 692.01,444.79 697.49,445.89"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="8.78" length="13.09" shape="703.30,547.88 699.23,546.33 696.31,544.49 694.53,542.36 693.90,539.93"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="13.89" length="20.39" shape="702.38,550.94 695.90,549.18 690.62,548.17 686.21,547.85 682.34,548.14"/>
    </edge>
    <edge id=":F4_2" function="internal">
        <lane id=":F4_2_0" index="0" speed="8.14" length="10.14" shape="702.38,550.94 695.91,549.79 692.46,550.73"/>
    </edge>
    <edge id=":F4_13" function="internal">
        <lane id=":F4_13_0" index="0" speed="8.14" length="10.38" shape="692.46,550.73 691.73,550.92 689.84,554.34 690.23,560.04"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="5.68" length="9.23" shape="696.48,558.64 696.23,555.88 696.98,554.19 698.72,553.57 701.45,554.01"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" speed="16.67" length="19.25" shape="696.48,558.64 695.23,553.15 694.50,549.37 694.11,545.54 693.90,539.93"/>
        <lane id=":F4_4_1" index="1" speed="16.67" length="19.25" shape="693.36,559.34 692.07,553.68 691.32,549.76 690.92,545.81 690.70,540.01"/>
    </edge>
    <edge id=":F4_6" function="internal">
        <lane id=":F4_6_0" index="0" speed="9.04" length="17.46" shape="693.36,559.34 691.62,553.96 689.20,550.30 686.11,548.36 682.34,548.14"/>
    </edge>
    <edge id=":F4_7" function="internal">
        <lane id=":F4_7_0" index="0" speed="6.97" length="9.97" shape="683.31,554.46 685.80,554.49 687.78,555.44 689.26,557.28 690.23,560.04"/>
    </edge>
    <edge id=":F4_8" function="internal">
        <lane id=":F4_8_0" index="0" speed="13.89" length="18.30" shape="683.31,554.46 689.26,553.61 693.95,553.17 697.86,553.27 701.45,554.01"/>
    </edge>
    <edge id=":F4_9" function="internal">
        <lane id=":F4_9_0" index="0" speed="8.68" length="2.94" shape="682.83,551.30 685.62,550.37"/>
    </edge>
    <edge id=":F4_14" function="internal">
        <lane id=":F4_14_0" index="0" speed="8.68" length="12.31" shape="685.62,550.37 686.37,550.12 688.86,547.85 690.30,544.48 690.70,540.01"/>
    </edge>
    <edge id=":F4_10" function="internal">
        <lane id=":F4_10_0" index="0" speed="7.32" length="10.57" shape="687.50,540.10 687.24,543.30 686.30,545.71 684.67,547.33 682.34,548.14"/>
    </edge>
    <edge id=":F4_11" function="internal">
        <lane id=":F4_11_0" index="0" speed="11.11" length="20.15" shape="687.50,540.10 687.83,544.63 688.50,550.11 689.36,555.57 690.23,560.04"/>
    </edge>
    <edge id=":F4_12" function="internal">
        <lane id=":F4_12_0" index="0" speed="11.03" length="21.11" shape="687.50,540.10 688.46,544.63 691.11,548.46 695.44,551.59 701.45,554.01"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="7.38" length="10.99" shape="734.94,705.12 732.47,704.93 730.47,703.71 728.92,701.46 727.84,698.20"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" speed="11.11" length="19.88" shape="734.94,705.12 730.44,705.38 725.01,705.32 719.59,704.98 715.12,704.39"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" speed="10.04" length="17.27" shape="734.94,705.12 729.95,706.22 726.13,708.19 723.50,711.03 722.04,714.74"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" speed="8.19" length="11.22" shape="728.31,716.04 729.30,712.90 730.80,710.56 732.81,709.03 735.32,708.29"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" speed="16.67" length="17.41" shape="728.31,716.04 729.28,710.79 729.49,707.11 728.99,703.43 727.84,698.20"/>
        <lane id=":F5_4_1" index="1" speed="16.67" length="17.41" shape="725.18,715.39 726.07,710.54 726.25,707.13 725.79,703.73 724.72,698.90"/>
    </edge>
    <edge id=":F5_6" function="internal">
        <lane id=":F5_6_0" index="0" speed="8.64" length="3.97" shape="725.18,715.39 725.23,711.42"/>
    </edge>
    <edge id=":F5_13" function="internal">
        <lane id=":F5_13_0" index="0" speed="8.64" length="12.98" shape="725.23,711.42 723.57,708.26 720.20,705.92 715.12,704.39"/>
    </edge>
    <edge id=":F5_7" function="internal">
        <lane id=":F5_7_0" index="0" speed="6.47" length="9.03" shape="714.53,707.53 716.87,708.33 718.39,709.69 719.07,711.61 718.91,714.09"/>
    </edge>
    <edge id=":F5_8" function="internal">
        <lane id=":F5_8_0" index="0" speed="11.11" length="20.85" shape="714.53,707.53 719.15,708.13 724.90,708.48 730.67,708.55 735.32,708.29"/>
    </edge>
    <edge id=":F5_9" function="internal">
        <lane id=":F5_9_0" index="0" speed="7.72" length="17.22" shape="714.53,707.53 719.91,707.89 723.41,706.57 725.01,703.57 724.72,698.90"/>
    </edge>
    <edge id=":F5_10" function="internal">
        <lane id=":F5_10_0" index="0" speed="6.12" length="10.32" shape="721.59,699.60 721.72,702.25 720.68,703.93 718.48,704.65 715.12,704.39"/>
    </edge>
    <edge id=":F5_11" function="internal">
        <lane id=":F5_11_0" index="0" speed="13.89" length="15.31" shape="721.59,699.60 722.34,702.98 722.81,706.22 722.78,709.93 722.04,714.74"/>
    </edge>
    <edge id=":F5_12" function="internal">
        <lane id=":F5_12_0" index="0" speed="9.33" length="4.47" shape="721.59,699.60 723.24,703.76"/>
    </edge>
    <edge id=":F5_14" function="internal">
        <lane id=":F5_14_0" index="0" speed="9.33" length="13.65" shape="723.24,703.76 723.30,703.92 726.16,706.80 730.16,708.26 735.32,708.29"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" speed="9.71" length="14.98" shape="699.80,806.08 698.50,810.24 696.54,813.40 693.91,815.58 690.63,816.76"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" speed="16.67" length="21.23" shape="699.80,806.08 698.49,812.18 697.71,816.80 697.57,821.45 698.18,827.62"/>
        <lane id=":F6_1_1" index="1" speed="16.67" length="21.23" shape="702.93,806.73 701.63,812.66 700.87,816.91 700.74,821.18 701.35,827.18"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" speed="8.90" length="4.61" shape="702.93,806.73 702.64,811.33"/>
    </edge>
    <edge id=":F6_15" function="internal">
        <lane id=":F6_15_0" index="0" speed="8.90" length="17.30" shape="702.64,811.33 702.53,813.02 704.36,817.30 708.42,819.57 714.72,819.84"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" speed="5.95" length="9.09" shape="714.09,813.47 711.48,813.36 709.79,812.42 709.03,810.64 709.20,808.03"/>
    </edge>
    <edge id=":F6_5" function="internal">
        <lane id=":F6_5_0" index="0" speed="16.67" length="23.56" shape="714.09,813.47 707.60,814.14 702.31,814.78 697.04,815.60 690.63,816.76"/>
        <lane id=":F6_5_1" index="1" speed="16.67" length="23.56" shape="714.40,816.66 707.96,817.32 702.77,817.95 697.59,818.75 691.22,819.90"/>
    </edge>
    <edge id=":F6_7" function="internal">
        <lane id=":F6_7_0" index="0" speed="9.05" length="19.00" shape="714.40,816.66 708.22,817.84 703.99,819.99 701.70,823.11 701.35,827.18"/>
    </edge>
    <edge id=":F6_8" function="internal">
        <lane id=":F6_8_0" index="0" speed="6.99" length="10.90" shape="707.69,826.31 707.84,823.77 709.06,821.84 711.35,820.53 714.72,819.84"/>
    </edge>
    <edge id=":F6_9" function="internal">
        <lane id=":F6_9_0" index="0" speed="16.67" length="19.06" shape="707.69,826.31 707.14,820.88 707.28,817.13 708.00,813.40 709.20,808.03"/>
        <lane id=":F6_9_1" index="1" speed="16.67" length="19.06" shape="704.52,826.75 703.93,821.00 704.05,817.02 704.80,813.06 706.06,807.38"/>
    </edge>
    <edge id=":F6_11" function="internal">
        <lane id=":F6_11_0" index="0" speed="8.59" length="3.25" shape="704.52,826.75 703.48,823.67"/>
    </edge>
    <edge id=":F6_16" function="internal">
        <lane id=":F6_16_0" index="0" speed="8.59" length="13.90" shape="703.48,823.67 703.22,822.89 700.57,820.47 696.57,819.47 691.22,819.90"/>
    </edge>
    <edge id=":F6_12" function="internal">
        <lane id=":F6_12_0" index="0" speed="6.40" length="9.04" shape="691.82,823.05 694.31,822.94 696.20,823.66 697.49,825.22 698.18,827.62"/>
    </edge>
    <edge id=":F6_13" function="internal">
        <lane id=":F6_13_0" index="0" speed="11.11" length="23.12" shape="691.82,823.05 696.77,822.22 703.25,821.28 709.73,820.42 714.72,819.84"/>
    </edge>
    <edge id=":F6_14" function="internal">
        <lane id=":F6_14_0" index="0" speed="11.82" length="22.55" shape="691.82,823.05 697.00,821.25 701.10,818.04 704.12,813.42 706.06,807.38"/>
    </edge>
    <edge id=":F7_0" function="internal">
        <lane id=":F7_0_0" index="0" speed="8.24" length="8.95" shape="723.24,908.32 721.21,907.18 719.67,905.68 718.62,903.80 718.04,901.55"/>
    </edge>
    <edge id=":F7_1" function="internal">
        <lane id=":F7_1_0" index="0" speed="11.11" length="26.62" shape="723.24,908.32 718.10,907.32 712.40,908.40 706.16,911.56 699.35,916.80"/>
    </edge>
    <edge id=":F7_2" function="internal">
        <lane id=":F7_2_0" index="0" speed="9.30" length="23.17" shape="723.24,908.32 718.38,907.52 714.50,909.60 711.59,914.57 709.66,922.43"/>
    </edge>
    <edge id=":F7_3" function="internal">
        <lane id=":F7_3_0" index="0" speed="8.08" length="17.17" shape="712.82,922.92 714.25,916.73 716.25,912.73 718.83,910.91 722.00,911.27"/>
    </edge>
    <edge id=":F7_4" function="internal">
        <lane id=":F7_4_0" index="0" speed="13.89" length="21.16" shape="712.82,922.92 713.66,918.96 714.65,914.31 715.23,908.74 714.87,901.99"/>
    </edge>
    <edge id=":F7_5" function="internal">
        <lane id=":F7_5_0" index="0" speed="7.35" length="2.30" shape="712.82,922.92 712.51,920.64"/>
    </edge>
    <edge id=":F7_13" function="internal">
        <lane id=":F7_13_0" index="0" speed="7.35" length="17.45" shape="712.51,920.64 712.12,917.77 708.87,914.77 704.23,914.31 699.35,916.80"/>
    </edge>
    <edge id=":F7_6" function="internal">
        <lane id=":F7_6_0" index="0" speed="5.46" length="10.10" shape="701.48,919.19 704.16,917.26 705.89,917.07 706.67,918.63 706.50,921.93"/>
    </edge>
    <edge id=":F7_7" function="internal">
        <lane id=":F7_7_0" index="0" speed="11.11" length="23.04" shape="701.48,919.19 707.51,914.49 712.93,911.60 717.77,910.53 722.00,911.27"/>
    </edge>
    <edge id=":F7_8" function="internal">
        <lane id=":F7_8_0" index="0" speed="13.20" length="22.24" shape="701.48,919.19 707.58,913.44 711.85,908.66 714.28,904.84 714.87,901.99"/>
    </edge>
    <edge id=":F7_9" function="internal">
        <lane id=":F7_9_0" index="0" speed="11.65" length="17.19" shape="708.53,902.86 708.22,905.67 706.59,908.93 703.64,912.64 699.35,916.80"/>
    </edge>
    <edge id=":F7_10" function="internal">
        <lane id=":F7_10_0" index="0" speed="16.67" length="19.80" shape="708.53,902.86 708.97,908.52 708.56,912.41 707.62,916.29 706.50,921.93"/>
        <lane id=":F7_10_1" index="1" speed="16.67" length="19.80" shape="711.70,902.42 712.17,908.34 711.77,912.43 710.82,916.52 709.66,922.43"/>
    </edge>
    <edge id=":F7_12" function="internal">
        <lane id=":F7_12_0" index="0" speed="10.22" length="2.38" shape="711.70,902.42 712.54,904.65"/>
    </edge>
    <edge id=":F7_14" function="internal">
        <lane id=":F7_14_0" index="0" speed="10.22" length="11.71" shape="712.54,904.65 712.59,904.78 714.60,907.03 717.74,909.20 722.00,911.27"/>
    </edge>
    <edge id=":F8_0" function="internal">
        <lane id=":F8_0_0" index="0" speed="6.78" length="9.02" shape="681.21,1084.51 680.50,1086.84 679.23,1088.47 677.38,1089.41 674.95,1089.66"/>
        <lane id=":F8_0_1" index="1" speed="8.24" length="13.76" shape="684.37,1085.00 683.30,1088.56 681.35,1091.05 678.53,1092.48 674.83,1092.85"/>
    </edge>
    <edge id=":F8_2" function="internal">
        <lane id=":F8_2_0" index="0" speed="8.40" length="16.29" shape="684.37,1085.00 684.17,1089.98 685.30,1093.67 687.78,1096.08 691.60,1097.21"/>
    </edge>
    <edge id=":F8_3" function="internal">
        <lane id=":F8_3_0" index="0" speed="6.99" length="10.97" shape="691.94,1094.03 689.55,1093.27 688.02,1091.59 687.35,1089.00 687.53,1085.49"/>
    </edge>
    <edge id=":F8_4" function="internal">
        <lane id=":F8_4_0" index="0" speed="13.89" length="17.39" shape="691.94,1094.03 688.42,1093.17 684.87,1091.77 680.61,1090.41 674.95,1089.66"/>
        <lane id=":F8_4_1" index="1" speed="13.89" length="17.39" shape="691.94,1094.03 674.83,1092.85"/>
    </edge>
    <edge id=":F8_6" function="internal">
        <lane id=":F8_6_0" index="0" speed="11.11" length="16.93" shape="674.70,1096.05 691.60,1097.21"/>
    </edge>
    <edge id=":F8_7" function="internal">
        <lane id=":F8_7_0" index="0" speed="9.47" length="18.50" shape="674.70,1096.05 679.68,1095.55 683.47,1093.63 686.09,1090.27 687.53,1085.49"/>
    </edge>
    <edge id=":G0_0" function="internal">
        <lane id=":G0_0_0" index="0" speed="13.89" length="18.92" shape="829.34,92.06 823.27,93.53 818.44,94.53 814.41,94.90 810.73,94.46"/>
    </edge>
    <edge id=":G0_1" function="internal">
        <lane id=":G0_1_0" index="0" speed="8.31" length="3.42" shape="830.09,95.18 826.96,96.54"/>
    </edge>
    <edge id=":G0_7" function="internal">
        <lane id=":G0_7_0" index="0" speed="8.31" length="15.00" shape="826.96,96.54 825.78,97.05 823.62,100.09 823.60,104.30 825.72,109.68"/>
    </edge>
    <edge id=":G0_2" function="internal">
        <lane id=":G0_2_0" index="0" speed="6.02" length="9.07" shape="828.54,108.17 827.66,105.74 827.87,103.80 829.18,102.35 831.58,101.40"/>
    </edge>
    <edge id=":G0_3" function="internal">
        <lane id=":G0_3_0" index="0" speed="11.11" length="23.16" shape="828.54,108.17 825.28,103.29 821.22,99.38 816.37,96.43 810.73,94.46"/>
    </edge>
    <edge id=":G0_4" function="internal">
        <lane id=":G0_4_0" index="0" speed="13.74" length="19.27" shape="809.19,100.67 815.29,102.49 820.07,104.59 823.55,106.99 825.72,109.68"/>
    </edge>
    <edge id=":G0_5" function="internal">
        <lane id=":G0_5_0" index="0" speed="16.67" length="21.97" shape="809.19,100.67 815.42,102.13 820.38,102.81 825.35,102.61 831.58,101.40"/>
        <lane id=":G0_5_1" index="1" speed="16.67" length="21.97" shape="809.96,97.56 815.95,99.02 820.39,99.70 824.84,99.50 830.83,98.29"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" speed="11.11" length="20.90" shape="856.29,148.95 852.99,147.61 849.57,144.69 846.04,140.17 842.41,134.07"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" speed="13.89" length="22.25" shape="856.29,148.95 852.19,148.13 847.28,146.91 841.49,145.28 834.80,143.24"/>
    </edge>
    <edge id=":G1_2" function="internal">
        <lane id=":G1_2_0" index="0" speed="8.62" length="3.25" shape="856.29,148.95 853.04,149.03"/>
    </edge>
    <edge id=":G1_12" function="internal">
        <lane id=":G1_12_0" index="0" speed="8.62" length="13.76" shape="853.04,149.03 852.29,149.05 849.20,150.84 847.00,154.31 845.71,159.48"/>
    </edge>
    <edge id=":G1_3" function="internal">
        <lane id=":G1_3_0" index="0" speed="6.45" length="9.03" shape="848.88,159.92 849.57,157.53 850.86,155.96 852.75,155.21 855.23,155.27"/>
    </edge>
    <edge id=":G1_4" function="internal">
        <lane id=":G1_4_0" index="0" speed="11.11" length="26.80" shape="848.88,159.92 848.50,154.41 846.79,146.79 844.51,139.27 842.41,134.07"/>
    </edge>
    <edge id=":G1_5" function="internal">
        <lane id=":G1_5_0" index="0" speed="10.94" length="23.95" shape="848.88,159.92 848.62,154.48 846.18,149.88 841.58,146.14 834.80,143.24"/>
    </edge>
    <edge id=":G1_6" function="internal">
        <lane id=":G1_6_0" index="0" speed="9.89" length="19.42" shape="833.84,146.29 839.51,148.67 843.38,151.66 845.45,155.26 845.71,159.48"/>
    </edge>
    <edge id=":G1_7" function="internal">
        <lane id=":G1_7_0" index="0" speed="13.89" length="22.70" shape="833.84,146.29 837.89,147.60 842.89,149.14 848.85,150.71 855.76,152.11"/>
    </edge>
    <edge id=":G1_8" function="internal">
        <lane id=":G1_8_0" index="0" speed="7.48" length="2.80" shape="833.84,146.29 836.64,146.38"/>
    </edge>
    <edge id=":G1_13" function="internal">
        <lane id=":G1_13_0" index="0" speed="7.48" length="16.93" shape="836.64,146.38 839.07,146.46 842.56,143.85 843.83,139.41 842.41,134.07"/>
    </edge>
    <edge id=":G1_9" function="internal">
        <lane id=":G1_9_0" index="0" speed="5.47" length="9.77" shape="839.59,135.58 840.75,138.49 840.50,140.22 838.84,140.79 835.77,140.18"/>
    </edge>
    <edge id=":G1_10" function="internal">
        <lane id=":G1_10_0" index="0" speed="11.11" length="24.83" shape="839.59,135.58 841.64,140.48 843.79,147.32 845.38,154.28 845.71,159.48"/>
    </edge>
    <edge id=":G1_11" function="internal">
        <lane id=":G1_11_0" index="0" speed="13.89" length="23.80" shape="839.59,135.58 843.64,142.30 847.69,147.30 851.73,150.57 855.76,152.11"/>
    </edge>
    <edge id=":G2_0" function="internal">
        <lane id=":G2_0_0" index="0" speed="7.00" length="11.55" shape="824.04,314.65 823.15,318.40 821.72,320.87 819.73,322.06 817.20,321.97"/>
    </edge>
    <edge id=":G2_1" function="internal">
        <lane id=":G2_1_0" index="0" speed="11.11" length="20.65" shape="824.04,314.65 823.48,319.25 822.92,324.92 822.46,330.59 822.19,335.21"/>
    </edge>
    <edge id=":G2_2" function="internal">
        <lane id=":G2_2_0" index="0" speed="8.55" length="17.28" shape="824.04,314.65 823.88,320.06 825.10,324.00 827.72,326.49 831.72,327.52"/>
    </edge>
    <edge id=":G2_3" function="internal">
        <lane id=":G2_3_0" index="0" speed="6.35" length="9.04" shape="832.13,321.13 829.68,320.62 828.04,319.44 827.22,317.60 827.21,315.09"/>
    </edge>
    <edge id=":G2_4" function="internal">
        <lane id=":G2_4_0" index="0" speed="13.89" length="15.03" shape="832.13,321.13 827.33,321.24 823.68,321.84 820.53,322.30 817.20,321.97"/>
    </edge>
    <edge id=":G2_5" function="internal">
        <lane id=":G2_5_0" index="0" speed="8.56" length="5.22" shape="831.93,324.32 827.83,324.78 826.91,325.38"/>
    </edge>
    <edge id=":G2_12" function="internal">
        <lane id=":G2_12_0" index="0" speed="8.56" length="11.48" shape="826.91,325.38 824.83,326.75 822.95,330.23 822.19,335.21"/>
    </edge>
    <edge id=":G2_6" function="internal">
        <lane id=":G2_6_0" index="0" speed="7.18" length="11.46" shape="825.38,335.33 825.89,331.77 827.12,329.28 829.06,327.86 831.72,327.52"/>
    </edge>
    <edge id=":G2_7" function="internal">
        <lane id=":G2_7_0" index="0" speed="11.11" length="20.32" shape="825.38,335.33 825.65,330.76 826.11,325.20 826.66,319.64 827.21,315.09"/>
    </edge>
    <edge id=":G2_8" function="internal">
        <lane id=":G2_8_0" index="0" speed="9.51" length="17.09" shape="825.38,335.33 825.03,330.32 823.55,326.43 820.94,323.64 817.20,321.97"/>
    </edge>
    <edge id=":G2_9" function="internal">
        <lane id=":G2_9_0" index="0" speed="7.57" length="10.51" shape="815.59,328.17 818.55,329.27 820.64,330.81 821.85,332.79 822.19,335.21"/>
    </edge>
    <edge id=":G2_10" function="internal">
        <lane id=":G2_10_0" index="0" speed="13.89" length="16.28" shape="815.59,328.17 820.71,328.88 824.72,328.48 828.20,327.77 831.72,327.52"/>
    </edge>
    <edge id=":G2_11" function="internal">
        <lane id=":G2_11_0" index="0" speed="8.40" length="5.32" shape="816.40,325.07 820.48,325.33 821.58,324.78"/>
    </edge>
    <edge id=":G2_13" function="internal">
        <lane id=":G2_13_0" index="0" speed="8.40" length="11.80" shape="821.58,324.78 823.65,323.76 825.89,320.34 827.21,315.09"/>
    </edge>
    <edge id=":G3_0" function="internal">
        <lane id=":G3_0_0" index="0" speed="6.73" length="9.95" shape="818.23,441.86 817.72,444.30 816.39,445.98 814.24,446.90 811.27,447.05"/>
    </edge>
    <edge id=":G3_1" function="internal">
        <lane id=":G3_1_0" index="0" speed="13.89" length="21.83" shape="818.23,441.86 817.69,446.06 816.88,451.15 816.62,457.11 817.72,463.91"/>
        <lane id=":G3_1_1" index="1" speed="13.89" length="21.83" shape="818.23,441.86 818.17,445.92 818.42,450.71 819.21,456.37 820.79,463.04"/>
    </edge>
    <edge id=":G3_3" function="internal">
        <lane id=":G3_3_0" index="0" speed="8.02" length="17.08" shape="818.23,441.86 818.65,447.22 820.38,450.73 823.41,452.38 827.74,452.19"/>
    </edge>
    <edge id=":G3_4" function="internal">
        <lane id=":G3_4_0" index="0" speed="6.54" length="10.91" shape="827.04,449.07 824.47,449.12 822.68,447.96 821.66,445.58 821.43,441.98"/>
    </edge>
    <edge id=":G3_5" function="internal">
        <lane id=":G3_5_0" index="0" speed="13.89" length="16.10" shape="827.04,449.07 823.61,449.79 820.22,450.27 816.24,450.44 811.06,450.25"/>
    </edge>
    <edge id=":G3_6" function="internal">
        <lane id=":G3_6_0" index="0" speed="8.68" length="3.84" shape="827.04,449.07 823.51,450.56"/>
    </edge>
    <edge id=":G3_14" function="internal">
        <lane id=":G3_14_0" index="0" speed="8.68" length="13.77" shape="823.51,450.56 823.05,450.75 820.68,453.64 819.93,457.73 820.79,463.04"/>
    </edge>
    <edge id=":G3_7" function="internal">
        <lane id=":G3_7_0" index="0" speed="6.53" length="9.50" shape="823.87,462.16 823.57,459.68 824.24,457.71 825.86,456.26 828.44,455.32"/>
    </edge>
    <edge id=":G3_8" function="internal">
        <lane id=":G3_8_0" index="0" speed="11.11" length="20.38" shape="823.87,462.16 822.89,457.68 822.07,452.14 821.54,446.56 821.43,441.98"/>
    </edge>
    <edge id=":G3_9" function="internal">
        <lane id=":G3_9_0" index="0" speed="10.55" length="18.76" shape="823.87,462.16 821.87,457.19 819.07,453.55 815.46,451.23 811.06,450.25"/>
    </edge>
    <edge id=":G3_10" function="internal">
        <lane id=":G3_10_0" index="0" speed="8.14" length="10.86" shape="810.63,456.63 812.99,457.22 814.96,458.62 816.53,460.85 817.72,463.91"/>
    </edge>
    <edge id=":G3_11" function="internal">
        <lane id=":G3_11_0" index="0" speed="16.67" length="17.51" shape="810.63,456.63 815.95,456.95 819.61,456.93 823.23,456.43 828.44,455.32"/>
        <lane id=":G3_11_1" index="1" speed="16.67" length="17.51" shape="810.84,453.44 815.89,453.74 819.36,453.72 822.80,453.25 827.74,452.19"/>
    </edge>
    <edge id=":G3_13" function="internal">
        <lane id=":G3_13_0" index="0" speed="8.82" length="4.49" shape="810.84,453.44 815.31,452.98"/>
    </edge>
    <edge id=":G3_15" function="internal">
        <lane id=":G3_15_0" index="0" speed="8.82" length="13.38" shape="815.31,452.98 818.56,450.91 820.60,447.25 821.43,441.98"/>
    </edge>
    <edge id=":G4_0" function="internal">
        <lane id=":G4_0_0" index="0" speed="7.21" length="12.85" shape="866.94,592.55 864.44,593.05 862.24,591.96 860.34,589.28 858.75,585.01"/>
    </edge>
    <edge id=":G4_1" function="internal">
        <lane id=":G4_1_0" index="0" speed="15.21" length="21.09" shape="866.94,592.55 861.62,594.53 857.61,594.59 853.49,593.35 847.86,591.42"/>
        <lane id=":G4_1_1" index="1" speed="16.04" length="21.09" shape="868.34,595.43 862.55,597.53 857.86,597.68 853.06,596.46 846.94,594.48"/>
    </edge>
    <edge id=":G4_3" function="internal">
        <lane id=":G4_3_0" index="0" speed="12.90" length="1.88" shape="868.34,595.43 866.76,596.44"/>
    </edge>
    <edge id=":G4_14" function="internal">
        <lane id=":G4_14_0" index="0" speed="12.90" length="16.41" shape="866.76,596.44 864.59,597.81 861.57,600.96 859.27,604.88 857.69,609.56"/>
    </edge>
    <edge id=":G4_4" function="internal">
        <lane id=":G4_4_0" index="0" speed="11.39" length="14.15" shape="860.80,610.30 861.87,608.00 863.94,605.71 867.04,603.44 871.14,601.19"/>
    </edge>
    <edge id=":G4_5" function="internal">
        <lane id=":G4_5_0" index="0" speed="11.11" length="25.48" shape="860.80,610.30 861.17,604.97 860.73,597.63 859.81,590.30 858.75,585.01"/>
    </edge>
    <edge id=":G4_6" function="internal">
        <lane id=":G4_6_0" index="0" speed="10.36" length="23.43" shape="860.80,610.30 860.91,605.24 858.64,600.92 853.98,597.33 846.94,594.48"/>
    </edge>
    <edge id=":G4_7" function="internal">
        <lane id=":G4_7_0" index="0" speed="9.26" length="18.53" shape="846.01,597.55 851.83,599.83 855.72,602.59 857.67,605.83 857.69,609.56"/>
    </edge>
    <edge id=":G4_8" function="internal">
        <lane id=":G4_8_0" index="0" speed="13.89" length="25.20" shape="846.01,597.55 850.69,599.34 857.00,601.55 864.10,602.67 871.14,601.19"/>
        <lane id=":G4_8_1" index="1" speed="13.89" length="25.20" shape="846.01,597.55 850.48,598.89 856.30,600.11 862.92,600.24 869.74,598.31"/>
    </edge>
    <edge id=":G4_10" function="internal">
        <lane id=":G4_10_0" index="0" speed="8.81" length="24.99" shape="846.01,597.55 853.49,598.78 858.11,597.10 859.86,592.51 858.75,585.01"/>
    </edge>
    <edge id=":G4_11" function="internal">
        <lane id=":G4_11_0" index="0" speed="5.62" length="9.29" shape="852.60,586.75 853.01,589.54 852.36,591.25 850.64,591.88 847.86,591.42"/>
    </edge>
    <edge id=":G4_12" function="internal">
        <lane id=":G4_12_0" index="0" speed="13.89" length="23.52" shape="852.60,586.75 854.71,593.69 856.61,599.94 857.77,605.29 857.69,609.56"/>
    </edge>
    <edge id=":G4_13" function="internal">
        <lane id=":G4_13_0" index="0" speed="9.22" length="21.75" shape="855.67,585.88 858.36,593.01 861.60,597.45 865.39,599.22 869.74,598.31"/>
    </edge>
    <edge id=":G5_0" function="internal">
        <lane id=":G5_0_0" index="0" speed="9.00" length="13.30" shape="839.91,683.67 838.60,687.74 836.88,690.74 834.75,692.68 832.20,693.54"/>
    </edge>
    <edge id=":G5_1" function="internal">
        <lane id=":G5_1_0" index="0" speed="11.11" length="25.26" shape="839.91,683.67 839.51,688.97 839.87,696.24 840.73,703.50 841.83,708.74"/>
    </edge>
    <edge id=":G5_2" function="internal">
        <lane id=":G5_2_0" index="0" speed="9.81" length="22.77" shape="839.91,683.67 839.66,689.08 841.77,693.36 846.24,696.51 853.07,698.54"/>
    </edge>
    <edge id=":G5_3" function="internal">
        <lane id=":G5_3_0" index="0" speed="8.08" length="15.09" shape="854.22,692.24 848.82,690.89 845.16,689.14 843.23,686.98 843.02,684.42"/>
    </edge>
    <edge id=":G5_4" function="internal">
        <lane id=":G5_4_0" index="0" speed="13.89" length="22.19" shape="854.22,692.24 847.32,691.60 841.38,691.99 836.35,692.83 832.20,693.54"/>
    </edge>
    <edge id=":G5_5" function="internal">
        <lane id=":G5_5_0" index="0" speed="8.81" length="23.86" shape="853.64,695.39 846.54,695.06 842.21,697.18 840.64,701.74 841.83,708.74"/>
    </edge>
    <edge id=":G5_6" function="internal">
        <lane id=":G5_6_0" index="0" speed="5.71" length="9.20" shape="847.93,706.83 847.48,704.13 848.08,702.37 849.75,701.56 852.49,701.68"/>
    </edge>
    <edge id=":G5_7" function="internal">
        <lane id=":G5_7_0" index="0" speed="13.89" length="23.66" shape="844.88,707.79 843.17,700.79 842.40,694.35 842.40,688.78 843.02,684.42"/>
    </edge>
    <edge id=":G5_8" function="internal">
        <lane id=":G5_8_0" index="0" speed="10.24" length="3.40" shape="844.88,707.79 843.64,704.62"/>
    </edge>
    <edge id=":G5_13" function="internal">
        <lane id=":G5_13_0" index="0" speed="10.24" length="17.15" shape="843.64,704.62 842.31,701.20 839.34,696.63 835.97,694.07 832.20,693.54"/>
    </edge>
    <edge id=":G5_9" function="internal">
        <lane id=":G5_9_0" index="0" speed="9.13" length="16.16" shape="832.58,696.72 835.14,697.23 837.54,699.41 839.76,703.24 841.83,708.74"/>
    </edge>
    <edge id=":G5_10" function="internal">
        <lane id=":G5_10_0" index="0" speed="13.89" length="20.62" shape="832.58,696.72 836.40,696.99 840.71,698.30 845.93,700.07 852.49,701.68"/>
        <lane id=":G5_10_1" index="1" speed="13.89" length="20.62" shape="832.58,696.72 836.49,696.50 840.99,696.73 846.41,697.41 853.07,698.54"/>
    </edge>
    <edge id=":G5_12" function="internal">
        <lane id=":G5_12_0" index="0" speed="10.17" length="17.20" shape="832.58,696.72 836.12,695.60 839.05,693.18 841.35,689.45 843.02,684.42"/>
    </edge>
    <edge id=":G6_0" function="internal">
        <lane id=":G6_0_0" index="0" speed="9.74" length="13.62" shape="883.23,799.57 880.15,798.55 877.60,796.69 875.57,793.99 874.07,790.46"/>
    </edge>
    <edge id=":G6_1" function="internal">
        <lane id=":G6_1_0" index="0" speed="16.67" length="20.42" shape="883.23,799.57 877.24,798.56 872.91,798.14 868.56,798.24 862.51,798.78"/>
        <lane id=":G6_1_1" index="1" speed="16.67" length="20.42" shape="882.67,802.72 876.83,801.72 872.79,801.32 868.72,801.42 862.82,801.96"/>
    </edge>
    <edge id=":G6_3" function="internal">
        <lane id=":G6_3_0" index="0" speed="10.42" length="19.09" shape="882.67,802.72 877.66,802.49 873.36,803.74 869.76,806.45 866.86,810.63"/>
    </edge>
    <edge id=":G6_4" function="internal">
        <lane id=":G6_4_0" index="0" speed="8.71" length="13.09" shape="872.54,813.58 874.81,809.86 877.16,807.34 879.59,806.01 882.10,805.87"/>
    </edge>
    <edge id=":G6_5" function="internal">
        <lane id=":G6_5_0" index="0" speed="16.08" length="8.78" shape="872.54,813.58 875.14,807.56 875.56,805.37"/>
        <lane id=":G6_5_1" index="1" speed="15.27" length="3.87" shape="869.70,812.11 871.30,808.58"/>
    </edge>
    <edge id=":G6_7" function="internal">
        <lane id=":G6_7_0" index="0" speed="7.39" length="2.77" shape="869.70,812.11 870.64,809.51"/>
    </edge>
    <edge id=":G6_14" function="internal">
        <lane id=":G6_14_0" index="0" speed="16.08" length="15.20" shape="875.56,805.37 876.15,802.27 875.74,796.85 874.07,790.46"/>
        <lane id=":G6_14_1" index="1" speed="15.27" length="17.74" shape="871.30,808.58 872.26,806.47 873.20,802.01 872.72,797.42 871.02,791.41"/>
    </edge>
    <edge id=":G6_15" function="internal">
        <lane id=":G6_15_0" index="0" speed="7.39" length="14.43" shape="870.64,809.51 871.48,807.19 870.93,803.87 868.05,802.12 862.82,801.96"/>
    </edge>
    <edge id=":G6_8" function="internal">
        <lane id=":G6_8_0" index="0" speed="5.62" length="9.30" shape="863.14,805.15 865.96,805.23 867.52,806.18 867.82,807.98 866.86,810.63"/>
    </edge>
    <edge id=":G6_9" function="internal">
        <lane id=":G6_9_0" index="0" speed="11.11" length="19.02" shape="863.14,805.15 867.51,804.93 872.64,804.99 877.76,805.31 882.10,805.87"/>
    </edge>
    <edge id=":G6_10" function="internal">
        <lane id=":G6_10_0" index="0" speed="8.58" length="19.02" shape="863.14,805.15 868.06,803.85 871.01,801.13 872.00,796.98 871.02,791.41"/>
    </edge>
    <edge id=":G6_11" function="internal">
        <lane id=":G6_11_0" index="0" speed="6.41" length="10.08" shape="867.96,792.37 868.29,794.90 867.49,796.82 865.56,798.11 862.51,798.78"/>
    </edge>
    <edge id=":G6_12" function="internal">
        <lane id=":G6_12_0" index="0" speed="11.11" length="18.60" shape="867.96,792.37 868.74,796.61 868.83,801.63 868.21,806.58 866.86,810.63"/>
    </edge>
    <edge id=":G6_13" function="internal">
        <lane id=":G6_13_0" index="0" speed="11.11" length="20.62" shape="867.96,792.37 870.21,797.57 873.31,801.55 877.28,804.32 882.10,805.87"/>
    </edge>
    <edge id=":G7_0" function="internal">
        <lane id=":G7_0_0" index="0" speed="7.97" length="13.21" shape="804.37,931.25 801.98,935.12 799.55,937.58 797.08,938.63 794.58,938.27"/>
    </edge>
    <edge id=":G7_1" function="internal">
        <lane id=":G7_1_0" index="0" speed="11.11" length="24.63" shape="804.37,931.25 802.55,936.16 800.79,943.01 799.49,949.96 799.02,955.18"/>
    </edge>
    <edge id=":G7_2" function="internal">
        <lane id=":G7_2_0" index="0" speed="9.14" length="21.63" shape="804.37,931.25 802.48,936.84 803.15,941.41 806.36,944.98 812.12,947.55"/>
    </edge>
    <edge id=":G7_3" function="internal">
        <lane id=":G7_3_0" index="0" speed="6.34" length="9.79" shape="813.92,941.41 811.20,940.23 809.65,938.64 809.27,936.62 810.05,934.19"/>
    </edge>
    <edge id=":G7_4" function="internal">
        <lane id=":G7_4_0" index="0" speed="13.89" length="19.47" shape="813.02,944.48 806.85,942.63 802.03,941.08 798.09,939.67 794.58,938.27"/>
    </edge>
    <edge id=":G7_5" function="internal">
        <lane id=":G7_5_0" index="0" speed="8.89" length="21.91" shape="813.02,944.48 806.79,943.58 802.37,945.06 799.78,948.93 799.02,955.18"/>
    </edge>
    <edge id=":G7_6" function="internal">
        <lane id=":G7_6_0" index="0" speed="5.95" length="9.09" shape="805.42,955.06 805.73,952.47 806.81,950.86 808.64,950.25 811.23,950.62"/>
    </edge>
    <edge id=":G7_7" function="internal">
        <lane id=":G7_7_0" index="0" speed="16.67" length="22.51" shape="805.42,955.06 805.41,948.83 805.93,944.21 807.36,939.79 810.05,934.19"/>
        <lane id=":G7_7_1" index="1" speed="16.67" length="22.51" shape="802.22,955.12 802.27,948.65 802.91,943.50 804.46,938.56 807.21,932.72"/>
    </edge>
    <edge id=":G7_9" function="internal">
        <lane id=":G7_9_0" index="0" speed="11.17" length="3.23" shape="802.22,955.12 801.92,951.90"/>
    </edge>
    <edge id=":G7_14" function="internal">
        <lane id=":G7_14_0" index="0" speed="11.17" length="16.28" shape="801.92,951.90 801.64,948.91 800.17,944.03 797.82,940.49 794.58,938.27"/>
    </edge>
    <edge id=":G7_10" function="internal">
        <lane id=":G7_10_0" index="0" speed="10.10" length="15.83" shape="793.34,941.22 795.74,942.95 797.48,945.86 798.58,949.94 799.02,955.18"/>
    </edge>
    <edge id=":G7_11" function="internal">
        <lane id=":G7_11_0" index="0" speed="13.89" length="20.06" shape="793.34,941.22 796.73,943.11 800.41,945.59 805.03,948.24 811.23,950.62"/>
        <lane id=":G7_11_1" index="1" speed="13.89" length="20.06" shape="793.34,941.22 796.88,942.64 800.89,944.07 805.83,945.66 812.12,947.55"/>
    </edge>
    <edge id=":G7_13" function="internal">
        <lane id=":G7_13_0" index="0" speed="9.22" length="18.02" shape="793.34,941.22 797.12,941.92 800.69,940.73 804.05,937.67 807.21,932.72"/>
    </edge>
    <edge id=":G8_0" function="internal">
        <lane id=":G8_0_0" index="0" speed="6.49" length="9.03" shape="813.89,1102.62 811.43,1102.34 809.65,1101.33 808.56,1099.61 808.17,1097.16"/>
        <lane id=":G8_0_1" index="1" speed="7.99" length="14.22" shape="813.98,1105.82 810.10,1105.37 807.31,1103.79 805.59,1101.08 804.97,1097.23"/>
    </edge>
    <edge id=":G8_2" function="internal">
        <lane id=":G8_2_0" index="0" speed="13.89" length="17.85" shape="813.98,1105.82 808.13,1105.92 803.59,1105.85 799.78,1105.64 796.15,1105.30"/>
    </edge>
    <edge id=":G8_3" function="internal">
        <lane id=":G8_3_0" index="0" speed="11.11" length="18.27" shape="795.81,1108.48 800.05,1108.81 804.93,1109.00 809.80,1109.07 814.06,1109.02"/>
    </edge>
    <edge id=":G8_4" function="internal">
        <lane id=":G8_4_0" index="0" speed="8.33" length="3.94" shape="795.81,1108.48 799.74,1108.17"/>
    </edge>
    <edge id=":G8_7" function="internal">
        <lane id=":G8_7_0" index="0" speed="8.33" length="13.01" shape="799.74,1108.17 799.90,1108.16 802.80,1106.17 804.48,1102.53 804.97,1097.23"/>
    </edge>
    <edge id=":G8_5" function="internal">
        <lane id=":G8_5_0" index="0" speed="6.92" length="11.34" shape="801.77,1097.29 801.48,1101.03 800.45,1103.61 798.67,1105.03 796.15,1105.30"/>
    </edge>
    <edge id=":G8_6" function="internal">
        <lane id=":G8_6_0" index="0" speed="9.24" length="19.42" shape="801.77,1097.29 802.62,1102.55 804.96,1106.25 808.77,1108.41 814.06,1109.02"/>
    </edge>
    <edge id=":H0_0" function="internal">
        <lane id=":H0_0_0" index="0" speed="13.89" length="26.00" shape="999.56,59.06 994.79,58.01 988.31,56.95 980.92,56.54 973.42,57.43"/>
        <lane id=":H0_0_1" index="1" speed="13.89" length="26.00" shape="999.56,59.06 994.91,58.49 988.68,58.51 981.55,59.17 974.17,60.54"/>
    </edge>
    <edge id=":H0_2" function="internal">
        <lane id=":H0_2_0" index="0" speed="10.57" length="23.56" shape="999.56,59.06 994.43,58.98 990.00,61.23 986.25,65.80 983.20,72.70"/>
    </edge>
    <edge id=":H0_3" function="internal">
        <lane id=":H0_3_0" index="0" speed="8.28" length="14.10" shape="989.27,74.74 991.17,70.16 993.28,67.06 995.61,65.44 998.15,65.30"/>
        <lane id=":H0_3_1" index="1" speed="9.49" length="18.81" shape="986.24,73.72 988.71,67.98 991.64,64.14 995.02,62.21 998.86,62.18"/>
    </edge>
    <edge id=":H0_5" function="internal">
        <lane id=":H0_5_0" index="0" speed="8.81" length="24.85" shape="986.24,73.72 987.68,66.34 986.15,61.68 981.65,59.75 974.17,60.54"/>
    </edge>
    <edge id=":H0_6" function="internal">
        <lane id=":H0_6_0" index="0" speed="5.63" length="9.28" shape="975.66,66.76 978.46,66.47 980.14,67.19 980.71,68.93 980.17,71.69"/>
    </edge>
    <edge id=":H0_7" function="internal">
        <lane id=":H0_7_0" index="0" speed="16.67" length="23.56" shape="975.66,66.76 981.91,65.24 986.90,64.33 991.89,64.27 998.15,65.30"/>
        <lane id=":H0_7_1" index="1" speed="16.67" length="23.56" shape="974.91,63.65 981.39,62.13 986.87,61.21 992.37,61.15 998.86,62.18"/>
    </edge>
    <edge id=":H1_0" function="internal">
        <lane id=":H1_0_0" index="0" speed="8.30" length="13.49" shape="952.34,154.64 950.56,158.91 948.53,161.83 946.25,163.41 943.73,163.64"/>
    </edge>
    <edge id=":H1_1" function="internal">
        <lane id=":H1_1_0" index="0" speed="16.67" length="21.41" shape="952.34,154.64 950.40,160.65 949.39,165.38 949.33,170.17 950.25,176.37"/>
        <lane id=":H1_1_1" index="1" speed="16.67" length="21.41" shape="955.37,155.66 953.46,161.42 952.48,165.58 952.45,169.81 953.39,175.76"/>
    </edge>
    <edge id=":H1_3" function="internal">
        <lane id=":H1_3_0" index="0" speed="9.07" length="20.37" shape="955.37,155.66 954.35,161.25 955.46,165.61 958.70,168.73 964.07,170.61"/>
    </edge>
    <edge id=":H1_4" function="internal">
        <lane id=":H1_4_0" index="0" speed="6.24" length="9.05" shape="965.30,164.33 962.92,163.50 961.48,162.11 960.99,160.18 961.44,157.69"/>
    </edge>
    <edge id=":H1_5" function="internal">
        <lane id=":H1_5_0" index="0" speed="13.89" length="21.63" shape="965.30,164.33 958.49,163.53 952.69,163.58 947.80,163.83 943.73,163.64"/>
    </edge>
    <edge id=":H1_6" function="internal">
        <lane id=":H1_6_0" index="0" speed="7.89" length="8.80" shape="964.69,167.47 958.95,167.00 956.05,167.94"/>
    </edge>
    <edge id=":H1_14" function="internal">
        <lane id=":H1_14_0" index="0" speed="7.89" length="9.01" shape="956.05,167.94 955.16,168.23 953.31,171.15 953.39,175.76"/>
    </edge>
    <edge id=":H1_7" function="internal">
        <lane id=":H1_7_0" index="0" speed="6.35" length="11.05" shape="956.54,175.16 956.55,172.52 957.81,170.89 960.32,170.25 964.07,170.61"/>
    </edge>
    <edge id=":H1_8" function="internal">
        <lane id=":H1_8_0" index="0" speed="13.89" length="18.57" shape="956.54,175.16 956.49,171.57 957.55,167.81 959.32,163.36 961.44,157.69"/>
        <lane id=":H1_8_1" index="1" speed="13.89" length="18.57" shape="956.54,175.16 956.01,171.44 956.01,167.38 956.74,162.59 958.41,156.67"/>
    </edge>
    <edge id=":H1_10" function="internal">
        <lane id=":H1_10_0" index="0" speed="10.54" length="18.44" shape="956.54,175.16 955.03,170.81 952.40,167.44 948.63,165.05 943.73,163.64"/>
    </edge>
    <edge id=":H1_11" function="internal">
        <lane id=":H1_11_0" index="0" speed="8.11" length="10.63" shape="942.67,169.95 945.60,170.77 947.84,172.11 949.39,173.98 950.25,176.37"/>
    </edge>
    <edge id=":H1_12" function="internal">
        <lane id=":H1_12_0" index="0" speed="13.89" length="21.45" shape="942.67,169.95 949.48,170.62 955.23,170.54 960.05,170.34 964.07,170.61"/>
    </edge>
    <edge id=":H1_13" function="internal">
        <lane id=":H1_13_0" index="0" speed="10.04" length="6.72" shape="943.20,166.80 948.34,166.87 949.81,166.29"/>
    </edge>
    <edge id=":H1_15" function="internal">
        <lane id=":H1_15_0" index="0" speed="10.04" length="13.45" shape="949.81,166.29 952.59,165.20 955.95,161.81 958.41,156.67"/>
    </edge>
    <edge id=":H2_0" function="internal">
        <lane id=":H2_0_0" index="0" speed="6.90" length="10.50" shape="992.18,329.45 989.68,329.54 987.69,328.55 986.22,326.50 985.25,323.39"/>
    </edge>
    <edge id=":H2_1" function="internal">
        <lane id=":H2_1_0" index="0" speed="16.67" length="18.70" shape="992.18,329.45 986.89,330.48 983.20,330.77 979.47,330.59 974.07,330.18"/>
        <lane id=":H2_1_1" index="1" speed="16.67" length="18.70" shape="992.88,332.57 987.33,333.66 983.45,333.98 979.54,333.80 973.86,333.37"/>
    </edge>
    <edge id=":H2_3" function="internal">
        <lane id=":H2_3_0" index="0" speed="10.64" length="2.02" shape="992.88,332.57 990.98,333.26"/>
    </edge>
    <edge id=":H2_13" function="internal">
        <lane id=":H2_13_0" index="0" speed="10.64" length="13.69" shape="990.98,333.26 989.16,333.91 986.14,336.08 983.80,339.11 982.15,342.98"/>
    </edge>
    <edge id=":H2_4" function="internal">
        <lane id=":H2_4_0" index="0" speed="9.47" length="12.32" shape="985.21,343.91 986.51,340.85 988.34,338.46 990.69,336.74 993.58,335.70"/>
    </edge>
    <edge id=":H2_5" function="internal">
        <lane id=":H2_5_0" index="0" speed="11.11" length="20.63" shape="985.21,343.91 985.97,339.37 986.14,333.70 985.85,327.99 985.25,323.39"/>
    </edge>
    <edge id=":H2_6" function="internal">
        <lane id=":H2_6_0" index="0" speed="8.39" length="18.50" shape="985.21,343.91 985.60,339.64 983.84,336.46 979.93,334.37 973.86,333.37"/>
    </edge>
    <edge id=":H2_7" function="internal">
        <lane id=":H2_7_0" index="0" speed="7.00" length="12.49" shape="973.66,336.57 978.03,337.21 980.90,338.50 982.28,340.42 982.15,342.98"/>
    </edge>
    <edge id=":H2_8" function="internal">
        <lane id=":H2_8_0" index="0" speed="11.11" length="19.97" shape="973.66,336.57 978.19,336.72 983.66,336.66 989.11,336.34 993.58,335.70"/>
    </edge>
    <edge id=":H2_9" function="internal">
        <lane id=":H2_9_0" index="0" speed="8.94" length="21.45" shape="973.66,336.57 979.76,336.08 983.72,333.73 985.55,329.50 985.25,323.39"/>
    </edge>
    <edge id=":H2_10" function="internal">
        <lane id=":H2_10_0" index="0" speed="6.03" length="9.07" shape="978.97,324.60 979.10,327.19 978.32,328.98 976.65,329.97 974.07,330.18"/>
    </edge>
    <edge id=":H2_11" function="internal">
        <lane id=":H2_11_0" index="0" speed="13.89" length="19.18" shape="982.11,324.00 983.08,330.22 983.35,335.19 983.01,339.30 982.15,342.98"/>
    </edge>
    <edge id=":H2_12" function="internal">
        <lane id=":H2_12_0" index="0" speed="8.98" length="18.54" shape="982.11,324.00 983.82,329.86 986.30,333.76 989.56,335.71 993.58,335.70"/>
    </edge>
    <edge id=":H3_0" function="internal">
        <lane id=":H3_0_0" index="0" speed="10.09" length="14.05" shape="961.51,410.89 959.96,414.79 957.98,417.77 955.55,419.83 952.68,420.98"/>
    </edge>
    <edge id=":H3_1" function="internal">
        <lane id=":H3_1_0" index="0" speed="11.11" length="24.51" shape="961.51,410.89 960.75,416.04 960.59,423.05 960.89,430.09 961.54,435.30"/>
    </edge>
    <edge id=":H3_2" function="internal">
        <lane id=":H3_2_0" index="0" speed="10.20" length="21.36" shape="961.51,410.89 960.85,416.05 962.22,420.56 965.61,424.43 971.03,427.66"/>
    </edge>
    <edge id=":H3_3" function="internal">
        <lane id=":H3_3_0" index="0" speed="8.52" length="14.61" shape="973.67,421.83 969.10,419.39 966.06,416.91 964.55,414.39 964.57,411.82"/>
    </edge>
    <edge id=":H3_4" function="internal">
        <lane id=":H3_4_0" index="0" speed="13.89" length="21.45" shape="973.67,421.83 967.23,419.80 961.59,419.45 956.74,420.07 952.68,420.98"/>
    </edge>
    <edge id=":H3_5" function="internal">
        <lane id=":H3_5_0" index="0" speed="8.14" length="4.40" shape="972.35,424.75 968.12,423.50"/>
    </edge>
    <edge id=":H3_13" function="internal">
        <lane id=":H3_13_0" index="0" speed="8.14" length="17.47" shape="968.12,423.50 966.25,422.95 962.42,424.11 960.85,428.22 961.54,435.30"/>
    </edge>
    <edge id=":H3_6" function="internal">
        <lane id=":H3_6_0" index="0" speed="5.56" length="9.39" shape="964.67,434.63 964.43,431.74 965.18,430.11 966.94,429.72 969.71,430.58"/>
    </edge>
    <edge id=":H3_7" function="internal">
        <lane id=":H3_7_0" index="0" speed="11.11" length="22.91" shape="964.67,434.63 964.01,429.67 963.68,423.19 963.83,416.72 964.57,411.82"/>
    </edge>
    <edge id=":H3_8" function="internal">
        <lane id=":H3_8_0" index="0" speed="9.43" length="20.28" shape="964.67,434.63 962.68,427.93 960.01,423.43 956.68,421.11 952.68,420.98"/>
    </edge>
    <edge id=":H3_9" function="internal">
        <lane id=":H3_9_0" index="0" speed="7.47" length="12.32" shape="954.08,427.23 956.60,427.27 958.69,428.63 960.33,431.31 961.54,435.30"/>
    </edge>
    <edge id=":H3_10" function="internal">
        <lane id=":H3_10_0" index="0" speed="15.52" length="17.54" shape="954.08,427.23 958.79,426.55 962.09,427.01 965.29,428.42 969.71,430.58"/>
        <lane id=":H3_10_1" index="1" speed="16.45" length="17.54" shape="953.38,424.11 958.69,423.31 962.42,423.75 966.05,425.26 971.03,427.66"/>
    </edge>
    <edge id=":H3_12" function="internal">
        <lane id=":H3_12_0" index="0" speed="11.19" length="4.13" shape="953.38,424.11 957.08,422.67 957.21,422.57"/>
    </edge>
    <edge id=":H3_14" function="internal">
        <lane id=":H3_14_0" index="0" speed="11.19" length="13.30" shape="957.21,422.57 960.18,420.14 962.67,416.53 964.57,411.82"/>
    </edge>
    <edge id=":H4_0" function="internal">
        <lane id=":H4_0_0" index="0" speed="11.11" length="21.41" shape="998.84,545.89 993.53,542.39 989.47,538.62 986.65,534.58 985.08,530.27"/>
    </edge>
    <edge id=":H4_1" function="internal">
        <lane id=":H4_1_0" index="0" speed="13.89" length="28.48" shape="998.84,545.89 992.17,543.03 985.40,541.97 978.51,542.71 971.51,545.25"/>
    </edge>
    <edge id=":H4_2" function="internal">
        <lane id=":H4_2_0" index="0" speed="8.87" length="23.96" shape="998.84,545.89 992.33,543.31 987.56,543.97 984.51,547.84 983.19,554.93"/>
    </edge>
    <edge id=":H4_3" function="internal">
        <lane id=":H4_3_0" index="0" speed="5.83" length="9.53" shape="989.58,555.27 990.10,552.38 991.29,550.78 993.15,550.47 995.68,551.45"/>
    </edge>
    <edge id=":H4_4" function="internal">
        <lane id=":H4_4_0" index="0" speed="13.89" length="24.91" shape="986.39,555.10 986.55,547.69 986.32,540.77 985.80,534.81 985.08,530.27"/>
    </edge>
    <edge id=":H4_5" function="internal">
        <lane id=":H4_5_0" index="0" speed="8.81" length="24.12" shape="986.39,555.10 985.80,547.91 983.12,543.87 978.36,542.98 971.51,545.25"/>
    </edge>
    <edge id=":H4_6" function="internal">
        <lane id=":H4_6_0" index="0" speed="5.69" length="9.22" shape="974.31,551.00 976.93,550.14 978.75,550.47 979.77,552.02 980.00,554.77"/>
    </edge>
    <edge id=":H4_7" function="internal">
        <lane id=":H4_7_0" index="0" speed="13.33" length="22.27" shape="974.31,551.00 979.80,549.01 985.19,548.42 990.49,549.23 995.68,551.45"/>
        <lane id=":H4_7_1" index="1" speed="14.21" length="25.38" shape="972.91,548.12 979.15,545.86 985.29,545.20 991.33,546.13 997.26,548.67"/>
    </edge>
    <edge id=":H4_9" function="internal">
        <lane id=":H4_9_0" index="0" speed="11.18" length="3.10" shape="972.91,548.12 975.56,546.52"/>
    </edge>
    <edge id=":H4_14" function="internal">
        <lane id=":H4_14_0" index="0" speed="11.18" length="20.30" shape="975.56,546.52 979.10,544.37 983.19,540.14 985.18,535.44 985.08,530.27"/>
    </edge>
    <edge id=":H4_10" function="internal">
        <lane id=":H4_10_0" index="0" speed="9.69" length="17.35" shape="981.95,530.94 981.62,533.58 979.54,536.36 975.70,539.29 970.11,542.37"/>
    </edge>
    <edge id=":H4_11" function="internal">
        <lane id=":H4_11_0" index="0" speed="13.89" length="24.02" shape="981.95,530.94 982.16,535.32 981.56,540.94 980.67,547.52 980.00,554.77"/>
        <lane id=":H4_11_1" index="1" speed="13.89" length="24.02" shape="981.95,530.94 982.66,535.35 983.16,541.02 983.36,547.66 983.19,554.93"/>
    </edge>
    <edge id=":H4_13" function="internal">
        <lane id=":H4_13_0" index="0" speed="13.89" length="24.11" shape="981.95,530.94 983.73,535.90 986.88,540.52 991.39,544.77 997.26,548.67"/>
    </edge>
    <edge id=":H5_0" function="internal">
        <lane id=":H5_0_0" index="0" speed="6.25" length="9.05" shape="972.04,707.89 971.55,710.37 970.38,711.99 968.54,712.76 966.01,712.66"/>
    </edge>
    <edge id=":H5_1" function="internal">
        <lane id=":H5_1_0" index="0" speed="13.89" length="22.03" shape="975.24,708.06 974.38,714.93 972.82,720.63 970.89,725.26 968.93,728.95"/>
    </edge>
    <edge id=":H5_2" function="internal">
        <lane id=":H5_2_0" index="0" speed="9.41" length="2.58" shape="975.24,708.06 975.44,710.63"/>
    </edge>
    <edge id=":H5_14" function="internal">
        <lane id=":H5_14_0" index="0" speed="9.41" length="17.49" shape="975.44,710.63 975.69,713.73 977.74,717.86 981.36,720.46 986.57,721.52"/>
    </edge>
    <edge id=":H5_3" function="internal">
        <lane id=":H5_3_0" index="0" speed="7.53" length="12.48" shape="986.73,718.32 984.31,717.60 982.65,715.70 981.76,712.63 981.63,708.39"/>
    </edge>
    <edge id=":H5_4" function="internal">
        <lane id=":H5_4_0" index="0" speed="13.89" length="21.48" shape="986.73,718.32 982.77,717.59 978.19,716.07 972.70,714.27 966.01,712.66"/>
        <lane id=":H5_4_1" index="1" speed="13.89" length="21.48" shape="986.73,718.32 982.68,718.08 977.90,717.65 972.21,716.93 965.44,715.81"/>
    </edge>
    <edge id=":H5_6" function="internal">
        <lane id=":H5_6_0" index="0" speed="11.11" length="21.88" shape="986.73,718.32 981.35,718.78 976.59,720.70 972.45,724.09 968.93,728.95"/>
    </edge>
    <edge id=":H5_7" function="internal">
        <lane id=":H5_7_0" index="0" speed="11.11" length="18.36" shape="971.70,730.55 974.68,726.42 978.14,723.54 982.11,721.91 986.57,721.52"/>
    </edge>
    <edge id=":H5_8" function="internal">
        <lane id=":H5_8_0" index="0" speed="13.89" length="24.04" shape="971.70,730.55 974.23,726.66 977.40,721.59 980.21,715.46 981.63,708.39"/>
        <lane id=":H5_8_1" index="1" speed="13.89" length="24.04" shape="971.70,730.55 973.73,726.63 975.81,721.51 977.51,715.32 978.43,708.23"/>
    </edge>
    <edge id=":H5_10" function="internal">
        <lane id=":H5_10_0" index="0" speed="8.46" length="20.16" shape="971.70,730.55 973.96,725.01 973.67,720.71 970.83,717.64 965.44,715.81"/>
    </edge>
    <edge id=":H5_11" function="internal">
        <lane id=":H5_11_0" index="0" speed="6.23" length="10.33" shape="964.29,722.10 967.49,723.06 969.33,724.53 969.81,726.49 968.93,728.95"/>
    </edge>
    <edge id=":H5_12" function="internal">
        <lane id=":H5_12_0" index="0" speed="13.89" length="22.36" shape="964.29,722.10 971.22,722.74 977.25,722.39 982.36,721.76 986.57,721.52"/>
    </edge>
    <edge id=":H5_13" function="internal">
        <lane id=":H5_13_0" index="0" speed="9.07" length="20.36" shape="964.86,718.96 970.55,719.17 974.70,717.45 977.33,713.80 978.43,708.23"/>
    </edge>
    <edge id=":H6_0" function="internal">
        <lane id=":H6_0_0" index="0" speed="8.03" length="10.55" shape="926.75,802.46 925.21,804.33 923.14,805.49 920.55,805.95 917.43,805.70"/>
    </edge>
    <edge id=":H6_1" function="internal">
        <lane id=":H6_1_0" index="0" speed="11.11" length="17.74" shape="926.75,802.46 924.88,806.21 923.18,810.60 921.89,815.10 921.25,819.22"/>
    </edge>
    <edge id=":H6_2" function="internal">
        <lane id=":H6_2_0" index="0" speed="7.77" length="16.48" shape="926.75,802.46 924.81,807.10 924.91,810.72 927.05,813.33 931.21,814.94"/>
    </edge>
    <edge id=":H6_3" function="internal">
        <lane id=":H6_3_0" index="0" speed="6.20" length="10.04" shape="931.87,811.80 929.45,810.84 928.25,809.22 928.28,806.96 929.52,804.05"/>
    </edge>
    <edge id=":H6_4" function="internal">
        <lane id=":H6_4_0" index="0" speed="13.89" length="15.30" shape="931.87,811.80 916.87,808.85"/>
    </edge>
    <edge id=":H6_5" function="internal">
        <lane id=":H6_5_0" index="0" speed="7.89" length="4.65" shape="931.87,811.80 927.45,811.47 927.25,811.54"/>
    </edge>
    <edge id=":H6_12" function="internal">
        <lane id=":H6_12_0" index="0" speed="7.89" length="10.67" shape="927.25,811.54 924.21,812.60 922.14,815.18 921.25,819.22"/>
    </edge>
    <edge id=":H6_6" function="internal">
        <lane id=":H6_6_0" index="0" speed="6.38" length="9.59" shape="924.44,819.42 925.00,816.95 926.32,815.38 928.39,814.71 931.21,814.94"/>
    </edge>
    <edge id=":H6_7" function="internal">
        <lane id=":H6_7_0" index="0" speed="11.11" length="16.30" shape="924.44,819.42 925.02,815.52 926.17,811.49 927.72,807.58 929.52,804.05"/>
    </edge>
    <edge id=":H6_8" function="internal">
        <lane id=":H6_8_0" index="0" speed="8.43" length="14.48" shape="924.44,819.42 924.18,815.34 922.84,812.22 920.40,810.05 916.87,808.85"/>
    </edge>
    <edge id=":H6_9" function="internal">
        <lane id=":H6_9_0" index="0" speed="7.02" length="9.74" shape="916.30,812.00 918.61,812.81 920.21,814.28 921.09,816.42 921.25,819.22"/>
    </edge>
    <edge id=":H6_10" function="internal">
        <lane id=":H6_10_0" index="0" speed="11.11" length="15.20" shape="916.30,812.00 931.21,814.94"/>
    </edge>
    <edge id=":H6_11" function="internal">
        <lane id=":H6_11_0" index="0" speed="9.92" length="3.77" shape="916.30,812.00 920.07,812.03"/>
    </edge>
    <edge id=":H6_13" function="internal">
        <lane id=":H6_13_0" index="0" speed="9.92" length="12.73" shape="920.07,812.03 923.53,810.71 926.68,808.06 929.52,804.05"/>
    </edge>
    <edge id=":H7_0" function="internal">
        <lane id=":H7_0_0" index="0" speed="6.08" length="9.06" shape="912.12,964.05 911.60,966.56 910.40,968.12 908.53,968.72 905.99,968.35"/>
    </edge>
    <edge id=":H7_1" function="internal">
        <lane id=":H7_1_0" index="0" speed="11.11" length="21.16" shape="912.12,964.05 912.16,968.76 912.68,974.62 913.58,980.42 914.75,984.97"/>
    </edge>
    <edge id=":H7_2" function="internal">
        <lane id=":H7_2_0" index="0" speed="8.95" length="18.60" shape="912.12,964.05 912.41,969.72 914.09,973.80 917.17,976.29 921.63,977.19"/>
    </edge>
    <edge id=":H7_3" function="internal">
        <lane id=":H7_3_0" index="0" speed="7.65" length="13.30" shape="921.70,973.99 918.68,973.33 916.61,971.48 915.49,968.46 915.32,964.25"/>
    </edge>
    <edge id=":H7_4" function="internal">
        <lane id=":H7_4_0" index="0" speed="13.89" length="16.87" shape="921.70,973.99 918.13,973.88 914.54,973.55 910.38,972.81 905.09,971.42"/>
    </edge>
    <edge id=":H7_5" function="internal">
        <lane id=":H7_5_0" index="0" speed="7.65" length="5.58" shape="921.70,973.99 917.15,974.59 916.36,975.19"/>
    </edge>
    <edge id=":H7_12" function="internal">
        <lane id=":H7_12_0" index="0" speed="7.65" length="10.93" shape="916.36,975.19 914.47,976.62 913.67,980.08 914.75,984.97"/>
    </edge>
    <edge id=":H7_6" function="internal">
        <lane id=":H7_6_0" index="0" speed="6.05" length="9.80" shape="917.76,983.89 917.08,980.91 917.50,978.80 919.02,977.56 921.63,977.19"/>
    </edge>
    <edge id=":H7_7" function="internal">
        <lane id=":H7_7_0" index="0" speed="11.11" length="19.87" shape="917.76,983.89 916.62,979.54 915.79,974.18 915.33,968.76 915.32,964.25"/>
    </edge>
    <edge id=":H7_8" function="internal">
        <lane id=":H7_8_0" index="0" speed="12.41" length="18.47" shape="917.76,983.89 915.65,979.44 912.83,975.88 909.31,973.21 905.09,971.42"/>
    </edge>
    <edge id=":H7_9" function="internal">
        <lane id=":H7_9_0" index="0" speed="10.88" length="14.07" shape="903.29,977.57 907.69,979.11 911.07,980.86 913.43,982.81 914.75,984.97"/>
    </edge>
    <edge id=":H7_10" function="internal">
        <lane id=":H7_10_0" index="0" speed="13.89" length="18.52" shape="903.29,977.57 909.17,978.58 913.89,978.31 917.90,977.57 921.63,977.19"/>
    </edge>
    <edge id=":H7_11" function="internal">
        <lane id=":H7_11_0" index="0" speed="8.35" length="4.44" shape="904.19,974.49 908.60,974.97"/>
    </edge>
    <edge id=":H7_13" function="internal">
        <lane id=":H7_13_0" index="0" speed="8.35" length="13.75" shape="908.60,974.97 908.74,974.98 912.12,973.44 914.31,969.86 915.32,964.25"/>
    </edge>
    <edge id=":H8_0" function="internal">
        <lane id=":H8_0_0" index="0" speed="7.38" length="10.56" shape="964.32,1097.45 961.86,1097.49 959.75,1096.55 958.00,1094.63 956.61,1091.74"/>
    </edge>
    <edge id=":H8_1" function="internal">
        <lane id=":H8_1_0" index="0" speed="16.67" length="15.19" shape="964.32,1097.45 959.97,1098.25 956.96,1098.61 953.92,1098.74 949.50,1098.85"/>
        <lane id=":H8_1_1" index="1" speed="16.67" length="15.19" shape="964.94,1100.59 960.43,1101.42 957.32,1101.80 954.17,1101.94 949.58,1102.04"/>
    </edge>
    <edge id=":H8_3" function="internal">
        <lane id=":H8_3_0" index="0" speed="11.11" length="15.98" shape="949.67,1105.24 953.58,1105.08 957.65,1104.80 961.71,1104.36 965.56,1103.73"/>
    </edge>
    <edge id=":H8_4" function="internal">
        <lane id=":H8_4_0" index="0" speed="8.26" length="4.11" shape="949.67,1105.24 953.70,1104.44"/>
    </edge>
    <edge id=":H8_7" function="internal">
        <lane id=":H8_7_0" index="0" speed="8.26" length="14.75" shape="953.70,1104.44 954.49,1104.28 957.25,1101.71 957.96,1097.53 956.61,1091.74"/>
    </edge>
    <edge id=":H8_5" function="internal">
        <lane id=":H8_5_0" index="0" speed="5.93" length="9.10" shape="953.60,1092.83 954.13,1095.40 953.63,1097.26 952.08,1098.40 949.50,1098.85"/>
    </edge>
    <edge id=":H8_6" function="internal">
        <lane id=":H8_6_0" index="0" speed="9.39" length="17.65" shape="953.60,1092.83 956.02,1098.16 958.82,1101.75 962.00,1103.61 965.56,1103.73"/>
    </edge>
    <edge id=":I0_0" function="internal">
        <lane id=":I0_0_0" index="0" speed="13.89" length="13.64" shape="1113.65,79.14 1109.71,80.84 1106.66,81.92 1103.84,82.31 1100.60,81.90"/>
    </edge>
    <edge id=":I0_1" function="internal">
        <lane id=":I0_1_0" index="0" speed="11.53" length="2.71" shape="1114.92,82.07 1112.65,83.56"/>
    </edge>
    <edge id=":I0_7" function="internal">
        <lane id=":I0_7_0" index="0" speed="11.53" length="13.53" shape="1112.65,83.56 1112.19,83.86 1109.92,86.69 1108.10,90.56 1106.74,95.45"/>
    </edge>
    <edge id=":I0_2" function="internal">
        <lane id=":I0_2_0" index="0" speed="10.43" length="13.20" shape="1109.87,96.11 1110.99,91.96 1112.42,88.73 1114.15,86.41 1116.18,85.01"/>
    </edge>
    <edge id=":I0_3" function="internal">
        <lane id=":I0_3_0" index="0" speed="9.29" length="19.28" shape="1109.87,96.11 1110.20,90.89 1108.77,86.78 1105.57,83.78 1100.60,81.90"/>
    </edge>
    <edge id=":I0_4" function="internal">
        <lane id=":I0_4_0" index="0" speed="6.56" length="9.07" shape="1099.19,88.14 1101.55,89.03 1103.07,90.43 1103.76,92.36 1103.61,94.80"/>
        <lane id=":I0_4_1" index="1" speed="8.04" length="14.18" shape="1099.90,85.02 1103.56,86.41 1105.92,88.61 1106.98,91.62 1106.74,95.45"/>
    </edge>
    <edge id=":I0_6" function="internal">
        <lane id=":I0_6_0" index="0" speed="13.89" length="16.59" shape="1099.90,85.02 1105.15,86.06 1109.30,86.43 1112.82,86.10 1116.18,85.01"/>
    </edge>
    <edge id=":I1_0" function="internal">
        <lane id=":I1_0_0" index="0" speed="6.54" length="9.03" shape="1085.24,182.17 1084.40,184.49 1083.01,186.00 1081.09,186.68 1078.62,186.55"/>
    </edge>
    <edge id=":I1_1" function="internal">
        <lane id=":I1_1_0" index="0" speed="16.67" length="18.00" shape="1085.24,182.17 1084.07,187.55 1083.43,191.30 1083.39,195.08 1084.03,200.52"/>
        <lane id=":I1_1_1" index="1" speed="16.67" length="18.00" shape="1088.38,182.83 1087.27,187.88 1086.65,191.40 1086.60,194.95 1087.20,200.05"/>
    </edge>
    <edge id=":I1_3" function="internal">
        <lane id=":I1_3_0" index="0" speed="7.49" length="5.67" shape="1088.38,182.83 1087.93,188.20 1088.04,188.46"/>
    </edge>
    <edge id=":I1_14" function="internal">
        <lane id=":I1_14_0" index="0" speed="7.49" length="11.72" shape="1088.04,188.46 1089.30,191.45 1092.48,192.57 1097.47,191.58"/>
    </edge>
    <edge id=":I1_4" function="internal">
        <lane id=":I1_4_0" index="0" speed="5.77" length="9.71" shape="1096.42,188.56 1093.69,189.08 1091.97,188.41 1091.24,186.55 1091.51,183.49"/>
    </edge>
    <edge id=":I1_5" function="internal">
        <lane id=":I1_5_0" index="0" speed="13.89" length="18.41" shape="1096.42,188.56 1092.88,189.18 1089.05,188.82 1084.45,187.83 1078.62,186.55"/>
        <lane id=":I1_5_1" index="1" speed="13.89" length="18.41" shape="1096.42,188.56 1092.82,189.68 1088.84,190.41 1084.04,190.50 1078.01,189.70"/>
    </edge>
    <edge id=":I1_7" function="internal">
        <lane id=":I1_7_0" index="0" speed="9.15" length="16.11" shape="1096.42,188.56 1091.95,190.63 1088.93,193.24 1087.34,196.38 1087.20,200.05"/>
    </edge>
    <edge id=":I1_8" function="internal">
        <lane id=":I1_8_0" index="0" speed="7.86" length="11.66" shape="1090.36,199.59 1090.52,197.12 1091.76,194.96 1094.07,193.11 1097.47,191.58"/>
    </edge>
    <edge id=":I1_9" function="internal">
        <lane id=":I1_9_0" index="0" speed="11.11" length="16.22" shape="1090.36,199.59 1090.09,195.68 1090.28,191.52 1090.79,187.37 1091.51,183.49"/>
    </edge>
    <edge id=":I1_10" function="internal">
        <lane id=":I1_10_0" index="0" speed="10.01" length="3.40" shape="1090.36,199.59 1089.27,196.37"/>
    </edge>
    <edge id=":I1_15" function="internal">
        <lane id=":I1_15_0" index="0" speed="10.01" length="13.52" shape="1089.27,196.37 1089.17,196.09 1086.71,193.27 1082.99,191.14 1078.01,189.70"/>
    </edge>
    <edge id=":I1_11" function="internal">
        <lane id=":I1_11_0" index="0" speed="8.13" length="10.90" shape="1077.39,192.84 1079.94,193.73 1081.89,195.31 1083.26,197.57 1084.03,200.52"/>
    </edge>
    <edge id=":I1_12" function="internal">
        <lane id=":I1_12_0" index="0" speed="11.11" length="20.25" shape="1077.39,192.84 1081.93,193.28 1087.50,193.18 1093.03,192.60 1097.47,191.58"/>
    </edge>
    <edge id=":I1_13" function="internal">
        <lane id=":I1_13_0" index="0" speed="9.28" length="19.25" shape="1077.39,192.84 1082.65,193.11 1086.76,191.64 1089.71,188.43 1091.51,183.49"/>
    </edge>
    <edge id=":I2_0" function="internal">
        <lane id=":I2_0_0" index="0" speed="7.18" length="9.75" shape="1111.87,304.55 1109.10,304.15 1107.02,303.11 1105.61,301.43 1104.89,299.10"/>
    </edge>
    <edge id=":I2_1" function="internal">
        <lane id=":I2_1_0" index="0" speed="16.67" length="17.69" shape="1111.87,304.55 1106.52,304.51 1102.85,304.78 1099.23,305.47 1094.00,306.66"/>
        <lane id=":I2_1_1" index="1" speed="16.67" length="17.69" shape="1111.79,307.75 1106.67,307.71 1103.16,307.98 1099.70,308.64 1094.70,309.78"/>
    </edge>
    <edge id=":I2_3" function="internal">
        <lane id=":I2_3_0" index="0" speed="8.73" length="1.93" shape="1111.79,307.75 1109.88,308.07"/>
    </edge>
    <edge id=":I2_14" function="internal">
        <lane id=":I2_14_0" index="0" speed="8.73" length="14.75" shape="1109.88,308.07 1108.00,308.39 1105.20,310.55 1103.39,314.20 1102.57,319.37"/>
    </edge>
    <edge id=":I2_4" function="internal">
        <lane id=":I2_4_0" index="0" speed="6.57" length="9.03" shape="1105.76,319.55 1106.25,317.13 1107.38,315.43 1109.18,314.43 1111.62,314.15"/>
    </edge>
    <edge id=":I2_5" function="internal">
        <lane id=":I2_5_0" index="0" speed="11.11" length="20.49" shape="1105.76,319.55 1105.85,314.94 1105.70,309.31 1105.37,303.68 1104.89,299.10"/>
    </edge>
    <edge id=":I2_6" function="internal">
        <lane id=":I2_6_0" index="0" speed="8.21" length="18.17" shape="1105.76,319.55 1105.33,314.29 1103.34,310.91 1099.80,309.40 1094.70,309.78"/>
    </edge>
    <edge id=":I2_7" function="internal">
        <lane id=":I2_7_0" index="0" speed="6.76" length="11.89" shape="1095.39,312.90 1098.70,312.67 1101.00,313.67 1102.29,315.90 1102.57,319.37"/>
    </edge>
    <edge id=":I2_8" function="internal">
        <lane id=":I2_8_0" index="0" speed="13.89" length="16.42" shape="1095.39,312.90 1098.84,312.61 1102.29,313.04 1106.34,313.71 1111.62,314.15"/>
        <lane id=":I2_8_1" index="1" speed="13.89" length="16.42" shape="1095.39,312.90 1098.85,312.11 1102.30,311.44 1106.38,311.01 1111.71,310.95"/>
    </edge>
    <edge id=":I2_10" function="internal">
        <lane id=":I2_10_0" index="0" speed="9.39" length="18.80" shape="1095.39,312.90 1100.17,311.10 1103.34,308.20 1104.91,304.20 1104.89,299.10"/>
    </edge>
    <edge id=":I2_11" function="internal">
        <lane id=":I2_11_0" index="0" speed="6.68" length="9.03" shape="1098.55,300.02 1098.57,302.48 1097.81,304.40 1096.29,305.79 1094.00,306.66"/>
    </edge>
    <edge id=":I2_12" function="internal">
        <lane id=":I2_12_0" index="0" speed="13.89" length="19.80" shape="1098.55,300.02 1099.82,306.47 1101.20,311.49 1102.26,315.62 1102.57,319.37"/>
    </edge>
    <edge id=":I2_13" function="internal">
        <lane id=":I2_13_0" index="0" speed="9.20" length="16.62" shape="1101.72,299.56 1102.96,304.46 1105.03,308.00 1107.95,310.16 1111.71,310.95"/>
    </edge>
    <edge id=":I3_0" function="internal">
        <lane id=":I3_0_0" index="0" speed="6.27" length="10.66" shape="1094.27,467.93 1093.71,471.42 1092.48,473.55 1090.59,474.30 1088.03,473.68"/>
    </edge>
    <edge id=":I3_1" function="internal">
        <lane id=":I3_1_0" index="0" speed="13.89" length="22.52" shape="1094.27,467.93 1093.53,472.12 1092.18,477.22 1090.90,483.26 1090.40,490.27"/>
        <lane id=":I3_1_1" index="1" speed="13.89" length="22.52" shape="1094.27,467.93 1093.60,490.22"/>
    </edge>
    <edge id=":I3_3" function="internal">
        <lane id=":I3_3_0" index="0" speed="8.14" length="21.68" shape="1094.27,467.93 1094.67,474.94 1096.85,478.76 1100.79,479.38 1106.50,476.81"/>
    </edge>
    <edge id=":I3_4" function="internal">
        <lane id=":I3_4_0" index="0" speed="5.58" length="9.37" shape="1103.08,471.40 1100.47,472.62 1098.67,472.48 1097.67,470.97 1097.47,468.10"/>
    </edge>
    <edge id=":I3_5" function="internal">
        <lane id=":I3_5_0" index="0" speed="11.14" length="15.86" shape="1103.08,471.40 1099.00,473.53 1095.13,474.62 1091.47,474.67 1088.03,473.68"/>
        <lane id=":I3_5_1" index="1" speed="12.17" length="19.03" shape="1104.79,474.10 1099.97,476.59 1095.35,477.84 1090.93,477.84 1086.71,476.59"/>
    </edge>
    <edge id=":I3_7" function="internal">
        <lane id=":I3_7_0" index="0" speed="12.36" length="4.19" shape="1104.79,474.10 1101.43,476.61"/>
    </edge>
    <edge id=":I3_14" function="internal">
        <lane id=":I3_14_0" index="0" speed="12.36" length="16.29" shape="1101.43,476.61 1099.84,477.80 1096.33,481.71 1094.25,485.86 1093.60,490.22"/>
    </edge>
    <edge id=":I3_8" function="internal">
        <lane id=":I3_8_0" index="0" speed="11.11" length="17.22" shape="1096.80,490.17 1097.37,486.65 1099.17,483.25 1102.22,479.97 1106.50,476.81"/>
    </edge>
    <edge id=":I3_9" function="internal">
        <lane id=":I3_9_0" index="0" speed="11.11" length="22.08" shape="1096.80,490.17 1097.47,468.10"/>
    </edge>
    <edge id=":I3_10" function="internal">
        <lane id=":I3_10_0" index="0" speed="10.86" length="17.92" shape="1096.80,490.17 1096.12,485.92 1094.21,482.24 1091.07,479.13 1086.71,476.59"/>
    </edge>
    <edge id=":I3_11" function="internal">
        <lane id=":I3_11_0" index="0" speed="8.48" length="10.66" shape="1084.07,482.42 1086.81,483.97 1088.78,485.80 1089.98,487.90 1090.40,490.27"/>
    </edge>
    <edge id=":I3_12" function="internal">
        <lane id=":I3_12_0" index="0" speed="13.12" length="22.20" shape="1085.39,479.50 1090.39,481.00 1095.58,481.05 1100.94,479.66 1106.50,476.81"/>
    </edge>
    <edge id=":I3_13" function="internal">
        <lane id=":I3_13_0" index="0" speed="8.52" length="5.60" shape="1085.39,479.50 1090.33,480.69 1090.81,480.49"/>
    </edge>
    <edge id=":I3_15" function="internal">
        <lane id=":I3_15_0" index="0" speed="8.52" length="15.23" shape="1090.81,480.49 1093.99,479.18 1096.37,474.99 1097.47,468.10"/>
    </edge>
    <edge id=":I4_0" function="internal">
        <lane id=":I4_0_0" index="0" speed="6.19" length="9.61" shape="1104.88,596.24 1102.05,596.62 1100.01,596.02 1098.76,594.44 1098.32,591.88"/>
    </edge>
    <edge id=":I4_1" function="internal">
        <lane id=":I4_1_0" index="0" speed="13.89" length="19.28" shape="1104.88,596.24 1098.73,597.49 1093.73,597.67 1089.60,596.93 1086.11,595.41"/>
    </edge>
    <edge id=":I4_2" function="internal">
        <lane id=":I4_2_0" index="0" speed="10.81" length="17.97" shape="1105.72,599.33 1101.14,601.13 1097.65,603.75 1095.23,607.19 1093.90,611.47"/>
    </edge>
    <edge id=":I4_3" function="internal">
        <lane id=":I4_3_0" index="0" speed="9.11" length="12.56" shape="1100.21,612.53 1101.16,608.60 1102.54,605.60 1104.33,603.55 1106.55,602.42"/>
    </edge>
    <edge id=":I4_4" function="internal">
        <lane id=":I4_4_0" index="0" speed="13.89" length="20.87" shape="1100.21,612.53 1100.63,605.85 1099.92,600.38 1098.88,595.83 1098.32,591.88"/>
    </edge>
    <edge id=":I4_5" function="internal">
        <lane id=":I4_5_0" index="0" speed="11.22" length="4.13" shape="1097.06,612.00 1096.98,607.87"/>
    </edge>
    <edge id=":I4_13" function="internal">
        <lane id=":I4_13_0" index="0" speed="11.22" length="17.07" shape="1096.98,607.87 1096.97,607.41 1095.12,603.12 1091.50,599.12 1086.11,595.41"/>
    </edge>
    <edge id=":I4_6" function="internal">
        <lane id=":I4_6_0" index="0" speed="9.00" length="13.38" shape="1082.95,600.98 1086.68,603.44 1089.22,605.92 1090.58,608.42 1090.75,610.93"/>
    </edge>
    <edge id=":I4_7" function="internal">
        <lane id=":I4_7_0" index="0" speed="13.89" length="22.89" shape="1084.53,598.20 1090.96,601.12 1096.99,602.65 1102.30,603.01 1106.55,602.42"/>
    </edge>
    <edge id=":I4_8" function="internal">
        <lane id=":I4_8_0" index="0" speed="8.14" length="20.69" shape="1084.53,598.20 1090.64,600.78 1094.98,600.59 1097.54,597.62 1098.32,591.88"/>
    </edge>
    <edge id=":I4_9" function="internal">
        <lane id=":I4_9_0" index="0" speed="5.66" length="9.25" shape="1091.92,591.97 1091.59,594.74 1090.52,596.23 1088.69,596.46 1086.11,595.41"/>
    </edge>
    <edge id=":I4_10" function="internal">
        <lane id=":I4_10_0" index="0" speed="16.67" length="19.34" shape="1091.92,591.97 1092.02,597.63 1091.98,601.50 1091.62,605.36 1090.75,610.93"/>
        <lane id=":I4_10_1" index="1" speed="16.67" length="19.34" shape="1095.12,591.92 1095.22,597.75 1095.18,601.75 1094.80,605.72 1093.90,611.47"/>
    </edge>
    <edge id=":I4_12" function="internal">
        <lane id=":I4_12_0" index="0" speed="8.43" length="8.18" shape="1095.12,591.92 1095.91,597.65 1097.13,599.72"/>
    </edge>
    <edge id=":I4_14" function="internal">
        <lane id=":I4_14_0" index="0" speed="8.43" length="10.69" shape="1097.13,599.72 1098.08,601.31 1101.62,602.90 1106.55,602.42"/>
    </edge>
    <edge id=":I5_0" function="internal">
        <lane id=":I5_0_0" index="0" speed="7.29" length="10.56" shape="1073.04,715.88 1072.18,718.75 1070.71,720.77 1068.64,721.92 1065.96,722.20"/>
    </edge>
    <edge id=":I5_1" function="internal">
        <lane id=":I5_1_0" index="0" speed="16.67" length="15.53" shape="1073.04,715.88 1070.87,731.35"/>
        <lane id=":I5_1_1" index="1" speed="16.67" length="15.53" shape="1076.19,716.41 1074.05,731.70"/>
    </edge>
    <edge id=":I5_3" function="internal">
        <lane id=":I5_3_0" index="0" speed="8.53" length="4.16" shape="1076.19,716.41 1076.28,720.57"/>
    </edge>
    <edge id=":I5_13" function="internal">
        <lane id=":I5_13_0" index="0" speed="8.53" length="13.17" shape="1076.28,720.57 1078.11,723.69 1081.68,725.77 1087.00,726.80"/>
    </edge>
    <edge id=":I5_4" function="internal">
        <lane id=":I5_4_0" index="0" speed="6.33" length="9.04" shape="1087.27,723.61 1084.83,723.05 1083.22,721.84 1082.44,719.98 1082.50,717.48"/>
    </edge>
    <edge id=":I5_5" function="internal">
        <lane id=":I5_5_0" index="0" speed="11.11" length="21.36" shape="1087.27,723.61 1065.96,722.20"/>
    </edge>
    <edge id=":I5_6" function="internal">
        <lane id=":I5_6_0" index="0" speed="8.91" length="17.46" shape="1087.27,723.61 1081.86,723.74 1077.86,725.13 1075.25,727.78 1074.05,731.70"/>
    </edge>
    <edge id=":I5_7" function="internal">
        <lane id=":I5_7_0" index="0" speed="7.60" length="12.44" shape="1077.23,732.05 1078.09,729.47 1080.01,727.74 1082.98,726.85 1087.00,726.80"/>
    </edge>
    <edge id=":I5_8" function="internal">
        <lane id=":I5_8_0" index="0" speed="13.89" length="15.26" shape="1077.23,732.05 1079.35,716.94"/>
    </edge>
    <edge id=":I5_9" function="internal">
        <lane id=":I5_9_0" index="0" speed="8.57" length="3.34" shape="1077.23,732.05 1076.97,728.72"/>
    </edge>
    <edge id=":I5_14" function="internal">
        <lane id=":I5_14_0" index="0" speed="8.57" length="13.86" shape="1076.97,728.72 1076.91,727.97 1074.93,724.97 1071.28,723.04 1065.96,722.20"/>
    </edge>
    <edge id=":I5_10" function="internal">
        <lane id=":I5_10_0" index="0" speed="6.38" length="9.04" shape="1065.80,725.40 1068.26,725.88 1069.92,727.03 1070.79,728.85 1070.87,731.35"/>
    </edge>
    <edge id=":I5_11" function="internal">
        <lane id=":I5_11_0" index="0" speed="11.11" length="21.25" shape="1065.80,725.40 1087.00,726.80"/>
    </edge>
    <edge id=":I5_12" function="internal">
        <lane id=":I5_12_0" index="0" speed="9.28" length="17.70" shape="1065.80,725.40 1071.16,725.09 1075.20,723.58 1077.93,720.86 1079.35,716.94"/>
    </edge>
    <edge id=":I6_0" function="internal">
        <lane id=":I6_0_0" index="0" speed="7.09" length="11.74" shape="1059.89,829.72 1059.10,833.58 1057.73,836.17 1055.78,837.48 1053.25,837.52"/>
    </edge>
    <edge id=":I6_1" function="internal">
        <lane id=":I6_1_0" index="0" speed="16.67" length="19.82" shape="1059.89,829.72 1059.20,835.70 1058.93,839.89 1059.29,844.04 1060.48,849.90"/>
        <lane id=":I6_1_1" index="1" speed="16.67" length="19.82" shape="1063.07,830.08 1062.41,835.76 1062.14,839.70 1062.46,843.61 1063.60,849.19"/>
    </edge>
    <edge id=":I6_3" function="internal">
        <lane id=":I6_3_0" index="0" speed="8.39" length="17.97" shape="1063.07,830.08 1063.09,835.71 1064.58,839.61 1067.55,841.79 1072.00,842.26"/>
    </edge>
    <edge id=":I6_4" function="internal">
        <lane id=":I6_4_0" index="0" speed="6.14" length="9.06" shape="1071.51,835.88 1068.96,835.71 1067.24,834.74 1066.34,832.98 1066.25,830.43"/>
    </edge>
    <edge id=":I6_5" function="internal">
        <lane id=":I6_5_0" index="0" speed="13.89" length="18.40" shape="1071.51,835.88 1065.49,836.57 1060.79,837.35 1056.88,837.80 1053.25,837.52"/>
    </edge>
    <edge id=":I6_6" function="internal">
        <lane id=":I6_6_0" index="0" speed="7.90" length="2.25" shape="1071.76,839.07 1069.56,839.53"/>
    </edge>
    <edge id=":I6_13" function="internal">
        <lane id=":I6_13_0" index="0" speed="7.90" length="13.13" shape="1069.56,839.53 1067.38,840.00 1064.57,841.99 1063.30,845.06 1063.60,849.19"/>
    </edge>
    <edge id=":I6_7" function="internal">
        <lane id=":I6_7_0" index="0" speed="6.39" length="9.64" shape="1066.72,848.47 1066.55,845.94 1067.38,844.06 1069.20,842.84 1072.00,842.26"/>
    </edge>
    <edge id=":I6_8" function="internal">
        <lane id=":I6_8_0" index="0" speed="11.11" length="18.10" shape="1066.72,848.47 1066.09,844.30 1065.86,839.49 1065.93,834.66 1066.25,830.43"/>
    </edge>
    <edge id=":I6_9" function="internal">
        <lane id=":I6_9_0" index="0" speed="10.95" length="18.37" shape="1066.72,848.47 1065.14,844.59 1062.37,841.48 1058.41,839.12 1053.25,837.52"/>
    </edge>
    <edge id=":I6_10" function="internal">
        <lane id=":I6_10_0" index="0" speed="9.24" length="12.87" shape="1052.59,840.65 1055.35,841.71 1057.59,843.60 1059.30,846.34 1060.48,849.90"/>
    </edge>
    <edge id=":I6_11" function="internal">
        <lane id=":I6_11_0" index="0" speed="11.11" length="19.52" shape="1052.59,840.65 1056.98,841.39 1062.26,841.98 1067.55,842.31 1072.00,842.26"/>
    </edge>
    <edge id=":I6_12" function="internal">
        <lane id=":I6_12_0" index="0" speed="9.07" length="19.92" shape="1052.59,840.65 1058.03,840.98 1062.12,839.39 1064.86,835.87 1066.25,830.43"/>
    </edge>
    <edge id=":I7_0" function="internal">
        <lane id=":I7_0_0" index="0" speed="8.64" length="13.36" shape="1105.70,974.89 1101.23,974.40 1097.86,973.33 1095.61,971.67 1094.47,969.41"/>
    </edge>
    <edge id=":I7_1" function="internal">
        <lane id=":I7_1_0" index="0" speed="13.89" length="22.17" shape="1105.70,974.89 1098.76,975.14 1092.84,976.07 1087.86,977.04 1083.72,977.45"/>
    </edge>
    <edge id=":I7_2" function="internal">
        <lane id=":I7_2_0" index="0" speed="8.65" length="16.92" shape="1105.58,978.08 1100.30,978.44 1096.49,979.97 1094.16,982.66 1093.31,986.53"/>
    </edge>
    <edge id=":I7_3" function="internal">
        <lane id=":I7_3_0" index="0" speed="6.48" length="9.03" shape="1099.71,986.69 1100.12,984.24 1101.22,982.53 1103.00,981.54 1105.46,981.28"/>
    </edge>
    <edge id=":I7_4" function="internal">
        <lane id=":I7_4_0" index="0" speed="13.89" length="18.24" shape="1099.71,986.69 1099.14,980.87 1097.59,976.49 1095.79,972.90 1094.47,969.41"/>
    </edge>
    <edge id=":I7_5" function="internal">
        <lane id=":I7_5_0" index="0" speed="8.88" length="3.75" shape="1096.51,986.61 1095.83,982.92"/>
    </edge>
    <edge id=":I7_13" function="internal">
        <lane id=":I7_13_0" index="0" speed="8.88" length="14.01" shape="1095.83,982.92 1095.79,982.70 1093.42,979.88 1089.40,978.12 1083.72,977.45"/>
    </edge>
    <edge id=":I7_6" function="internal">
        <lane id=":I7_6_0" index="0" speed="6.77" length="9.89" shape="1083.65,980.65 1086.53,981.06 1088.57,982.17 1089.76,983.96 1090.11,986.45"/>
    </edge>
    <edge id=":I7_7" function="internal">
        <lane id=":I7_7_0" index="0" speed="11.11" length="21.82" shape="1083.65,980.65 1105.46,981.28"/>
    </edge>
    <edge id=":I7_8" function="internal">
        <lane id=":I7_8_0" index="0" speed="8.45" length="18.96" shape="1083.65,980.65 1089.37,980.05 1093.08,977.98 1094.78,974.44 1094.47,969.41"/>
    </edge>
    <edge id=":I7_9" function="internal">
        <lane id=":I7_9_0" index="0" speed="6.23" length="9.72" shape="1088.23,970.84 1088.52,973.78 1087.87,975.86 1086.27,977.08 1083.72,977.45"/>
    </edge>
    <edge id=":I7_10" function="internal">
        <lane id=":I7_10_0" index="0" speed="16.67" length="16.20" shape="1088.23,970.84 1089.29,975.41 1089.90,978.57 1090.15,981.77 1090.11,986.45"/>
        <lane id=":I7_10_1" index="1" speed="16.67" length="16.20" shape="1091.35,970.13 1092.46,974.93 1093.10,978.25 1093.35,981.62 1093.31,986.53"/>
    </edge>
    <edge id=":I7_12" function="internal">
        <lane id=":I7_12_0" index="0" speed="10.35" length="7.83" shape="1091.35,970.13 1093.15,974.84 1094.97,976.95"/>
    </edge>
    <edge id=":I7_14" function="internal">
        <lane id=":I7_14_0" index="0" speed="10.35" length="11.70" shape="1094.97,976.95 1096.10,978.27 1100.21,980.42 1105.46,981.28"/>
    </edge>
    <edge id=":I8_0" function="internal">
        <lane id=":I8_0_0" index="0" speed="7.79" length="11.13" shape="1088.06,1068.30 1087.50,1070.42 1085.94,1072.16 1083.38,1073.53 1079.82,1074.52"/>
        <lane id=":I8_0_1" index="1" speed="9.09" length="15.47" shape="1091.26,1068.38 1090.52,1071.65 1088.47,1074.29 1085.11,1076.29 1080.44,1077.66"/>
    </edge>
    <edge id=":I8_2" function="internal">
        <lane id=":I8_2_0" index="0" speed="9.41" length="17.22" shape="1091.26,1068.38 1091.80,1072.80 1093.67,1076.26 1096.85,1078.78 1101.37,1080.34"/>
    </edge>
    <edge id=":I8_3" function="internal">
        <lane id=":I8_3_0" index="0" speed="7.48" length="10.56" shape="1102.03,1077.21 1100.04,1076.31 1098.66,1074.56 1097.86,1071.97 1097.66,1068.54"/>
    </edge>
    <edge id=":I8_4" function="internal">
        <lane id=":I8_4_0" index="0" speed="13.89" length="22.17" shape="1102.03,1077.21 1097.87,1076.08 1092.77,1074.75 1086.74,1073.98 1079.82,1074.52"/>
        <lane id=":I8_4_1" index="1" speed="13.89" length="22.17" shape="1102.03,1077.21 1097.97,1076.57 1093.08,1076.32 1087.26,1076.63 1080.44,1077.66"/>
    </edge>
    <edge id=":I8_6" function="internal">
        <lane id=":I8_6_0" index="0" speed="13.89" length="20.21" shape="1081.06,1080.80 1084.84,1080.52 1089.09,1081.01 1094.24,1082.06 1100.71,1083.47"/>
        <lane id=":I8_6_1" index="1" speed="13.89" length="20.21" shape="1081.06,1080.80 1084.93,1080.03 1089.38,1079.43 1094.76,1079.41 1101.37,1080.34"/>
    </edge>
    <edge id=":I8_8" function="internal">
        <lane id=":I8_8_0" index="0" speed="10.23" length="19.82" shape="1081.06,1080.80 1086.83,1079.05 1090.99,1076.41 1093.53,1072.88 1094.46,1068.46"/>
    </edge>
    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" speed="7.66" length="12.79" shape="1216.71,43.31 1214.85,40.34 1212.48,38.67 1209.61,38.30 1206.24,39.21"/>
        <lane id=":J0_0_1" index="1" speed="6.08" length="7.67" shape="1213.79,44.61 1212.67,42.83 1211.25,41.83 1209.53,41.60 1207.50,42.15"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" speed="3.90" length="2.56" shape="1208.77,45.09 1209.45,44.91 1210.02,44.98 1210.49,45.32 1210.87,45.91"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="16.67" length="20.24" shape="1255.51,147.60 1256.55,141.51 1256.91,137.03 1256.18,132.68 1253.99,126.99"/>
        <lane id=":J1_0_1" index="1" speed="16.67" length="20.24" shape="1252.36,147.07 1253.36,141.43 1253.74,137.43 1253.11,133.55 1251.07,128.30"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="8.15" length="5.54" shape="1252.36,147.07 1252.44,141.53"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="8.15" length="14.88" shape="1252.44,141.53 1252.44,141.40 1250.38,138.10 1246.16,137.16 1239.78,138.57"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="5.69" length="9.22" shape="1240.84,141.59 1243.54,141.04 1245.31,141.59 1246.14,143.24 1246.05,146.00"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="8.95" length="19.15" shape="1240.84,141.59 1246.72,138.93 1250.39,135.83 1251.84,132.29 1251.07,128.30"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" speed="7.67" length="13.77" shape="1248.15,129.60 1248.50,132.13 1247.22,134.46 1244.32,136.61 1239.78,138.57"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="13.89" length="17.24" shape="1248.15,129.60 1249.37,133.00 1249.97,136.64 1249.92,141.00 1249.20,146.53"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.54" length="8.13" shape="1219.51,302.51 1218.85,304.59 1217.68,306.07 1216.01,306.93 1213.84,307.17"/>
        <lane id=":J2_0_1" index="1" speed="8.04" length="12.77" shape="1222.66,303.04 1221.63,306.32 1219.80,308.64 1217.17,309.98 1213.76,310.37"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="13.89" length="20.81" shape="1222.66,303.04 1222.04,309.73 1222.41,315.20 1223.38,319.71 1224.52,323.55"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="13.89" length="19.03" shape="1227.58,322.62 1226.96,318.99 1227.15,315.00 1227.89,310.19 1228.97,304.11"/>
        <lane id=":J2_3_1" index="1" speed="13.89" length="19.03" shape="1227.58,322.62 1226.46,318.95 1225.55,314.84 1225.21,309.86 1225.82,303.58"/>
    </edge>
    <edge id=":J2_5" function="internal">
        <lane id=":J2_5_0" index="0" speed="10.72" length="19.85" shape="1227.58,322.62 1225.34,317.36 1222.30,313.56 1218.43,311.23 1213.76,310.37"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="9.02" length="13.81" shape="1213.59,316.77 1217.62,317.28 1220.79,318.58 1223.08,320.67 1224.52,323.55"/>
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" speed="9.30" length="17.42" shape="1213.68,313.57 1218.33,313.04 1221.91,311.20 1224.40,308.05 1225.82,303.58"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="11.11" length="19.10" shape="1248.12,395.83 1247.48,391.48 1246.49,386.42 1245.35,381.39 1244.20,377.15"/>
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" speed="7.44" length="5.05" shape="1248.12,395.83 1246.93,391.14 1246.78,390.98"/>
    </edge>
    <edge id=":J3_6" function="internal">
        <lane id=":J3_6_0" index="0" speed="7.44" length="11.28" shape="1246.78,390.98 1244.68,388.69 1241.35,388.47 1236.96,390.47"/>
    </edge>
    <edge id=":J3_2" function="internal">
        <lane id=":J3_2_0" index="0" speed="5.75" length="9.17" shape="1238.67,393.17 1241.14,392.05 1243.00,392.17 1244.27,393.55 1244.94,396.18"/>
    </edge>
    <edge id=":J3_3" function="internal">
        <lane id=":J3_3_0" index="0" speed="10.08" length="18.39" shape="1238.67,393.17 1242.29,390.10 1244.41,386.41 1245.05,382.09 1244.20,377.15"/>
    </edge>
    <edge id=":J3_4" function="internal">
        <lane id=":J3_4_0" index="0" speed="8.29" length="12.17" shape="1241.14,378.08 1241.34,380.56 1240.42,383.00 1238.39,385.40 1235.24,387.77"/>
    </edge>
    <edge id=":J3_5" function="internal">
        <lane id=":J3_5_0" index="0" speed="11.11" length="18.51" shape="1241.14,378.08 1242.27,382.23 1243.37,387.06 1244.31,391.93 1244.94,396.18"/>
    </edge>
    <edge id=":J4_0" function="internal">
        <lane id=":J4_0_0" index="0" speed="11.11" length="20.93" shape="1261.93,568.53 1263.38,564.09 1264.56,558.41 1265.25,552.66 1265.25,548.00"/>
    </edge>
    <edge id=":J4_1" function="internal">
        <lane id=":J4_1_0" index="0" speed="7.38" length="6.76" shape="1261.93,568.53 1263.56,563.14 1263.30,562.04"/>
    </edge>
    <edge id=":J4_6" function="internal">
        <lane id=":J4_6_0" index="0" speed="7.38" length="11.34" shape="1263.30,562.04 1262.79,559.81 1259.61,558.54 1254.04,559.34"/>
    </edge>
    <edge id=":J4_2" function="internal">
        <lane id=":J4_2_0" index="0" speed="5.53" length="9.47" shape="1254.87,562.43 1257.79,562.01 1259.45,562.67 1259.85,564.42 1259.00,567.24"/>
    </edge>
    <edge id=":J4_3" function="internal">
        <lane id=":J4_3_0" index="0" speed="9.89" length="19.66" shape="1254.87,562.43 1259.89,560.35 1263.29,557.25 1265.08,553.13 1265.25,548.00"/>
    </edge>
    <edge id=":J4_4" function="internal">
        <lane id=":J4_4_0" index="0" speed="8.11" length="12.91" shape="1262.07,548.36 1261.74,550.85 1260.16,553.00 1257.31,554.80 1253.20,556.25"/>
    </edge>
    <edge id=":J4_5" function="internal">
        <lane id=":J4_5_0" index="0" speed="11.11" length="19.27" shape="1262.07,548.36 1262.11,552.76 1261.50,557.94 1260.41,563.06 1259.00,567.24"/>
    </edge>
    <edge id=":J5_0" function="internal">
        <lane id=":J5_0_0" index="0" speed="6.83" length="7.51" shape="1188.04,728.01 1187.03,729.67 1185.68,730.81 1184.00,731.42 1181.98,731.50"/>
    </edge>
    <edge id=":J5_1" function="internal">
        <lane id=":J5_1_0" index="0" speed="11.11" length="11.57" shape="1188.04,728.01 1186.87,731.01 1186.31,733.51 1186.30,736.07 1186.76,739.26"/>
    </edge>
    <edge id=":J5_2" function="internal">
        <lane id=":J5_2_0" index="0" speed="11.11" length="9.70" shape="1189.91,738.69 1189.45,735.87 1189.41,733.88 1189.88,731.94 1190.97,729.31"/>
    </edge>
    <edge id=":J5_3" function="internal">
        <lane id=":J5_3_0" index="0" speed="8.09" length="3.35" shape="1189.91,738.69 1188.96,735.75 1188.80,735.54"/>
    </edge>
    <edge id=":J5_6" function="internal">
        <lane id=":J5_6_0" index="0" speed="8.09" length="8.27" shape="1188.80,735.54 1187.33,733.58 1185.00,732.16 1181.98,731.50"/>
    </edge>
    <edge id=":J5_4" function="internal">
        <lane id=":J5_4_0" index="0" speed="6.58" length="7.40" shape="1181.72,734.69 1183.64,735.11 1185.12,736.01 1186.16,737.40 1186.76,739.26"/>
    </edge>
    <edge id=":J5_5" function="internal">
        <lane id=":J5_5_0" index="0" speed="8.32" length="11.50" shape="1181.72,734.69 1184.79,734.56 1187.35,733.62 1189.41,731.87 1190.97,729.31"/>
    </edge>
    <edge id=":J6_0" function="internal">
        <lane id=":J6_0_0" index="0" speed="11.11" length="18.13" shape="1207.12,837.51 1206.70,833.29 1206.07,828.51 1205.35,823.74 1204.64,819.56"/>
    </edge>
    <edge id=":J6_1" function="internal">
        <lane id=":J6_1_0" index="0" speed="8.14" length="4.15" shape="1207.12,837.51 1206.24,833.71 1206.09,833.51"/>
    </edge>
    <edge id=":J6_6" function="internal">
        <lane id=":J6_6_0" index="0" speed="8.14" length="10.60" shape="1206.09,833.51 1204.27,831.10 1201.19,829.68 1197.01,829.45"/>
    </edge>
    <edge id=":J6_2" function="internal">
        <lane id=":J6_2_0" index="0" speed="6.68" length="9.58" shape="1197.25,832.64 1200.02,832.78 1202.05,833.68 1203.35,835.33 1203.93,837.75"/>
    </edge>
    <edge id=":J6_3" function="internal">
        <lane id=":J6_3_0" index="0" speed="8.51" length="17.45" shape="1197.25,832.64 1201.33,831.54 1203.91,829.00 1205.02,825.01 1204.64,819.56"/>
    </edge>
    <edge id=":J6_4" function="internal">
        <lane id=":J6_4_0" index="0" speed="6.29" length="9.04" shape="1201.49,820.13 1201.58,822.65 1200.82,824.51 1199.22,825.71 1196.76,826.26"/>
    </edge>
    <edge id=":J6_5" function="internal">
        <lane id=":J6_5_0" index="0" speed="11.11" length="17.79" shape="1201.49,820.13 1202.19,824.26 1202.90,828.92 1203.52,833.58 1203.93,837.75"/>
    </edge>
    <edge id=":J7_0" function="internal">
        <lane id=":J7_0_0" index="0" speed="13.89" length="18.87" shape="1222.52,986.45 1220.22,980.67 1218.50,976.09 1217.37,972.22 1216.80,968.55"/>
    </edge>
    <edge id=":J7_1" function="internal">
        <lane id=":J7_1_0" index="0" speed="9.73" length="2.53" shape="1219.54,987.63 1218.13,985.53"/>
    </edge>
    <edge id=":J7_6" function="internal">
        <lane id=":J7_6_0" index="0" speed="9.73" length="12.17" shape="1218.13,985.53 1217.95,985.27 1215.30,983.53 1211.59,982.41 1206.81,981.90"/>
    </edge>
    <edge id=":J7_2" function="internal">
        <lane id=":J7_2_0" index="0" speed="7.72" length="8.98" shape="1206.69,985.10 1209.01,985.47 1210.94,986.41 1212.46,987.92 1213.59,989.98"/>
    </edge>
    <edge id=":J7_3" function="internal">
        <lane id=":J7_3_0" index="0" speed="9.54" length="22.39" shape="1206.69,985.10 1211.59,984.22 1214.90,981.17 1216.64,975.95 1216.80,968.55"/>
    </edge>
    <edge id=":J7_4" function="internal">
        <lane id=":J7_4_0" index="0" speed="7.62" length="13.88" shape="1213.61,968.78 1213.48,973.23 1212.32,976.36 1210.14,978.19 1206.93,978.70"/>
    </edge>
    <edge id=":J7_5" function="internal">
        <lane id=":J7_5_0" index="0" speed="13.89" length="20.38" shape="1213.61,968.78 1213.71,972.71 1213.85,977.18 1214.60,982.45 1216.56,988.81"/>
    </edge>
    <edge id=":J8_0" function="internal">
        <lane id=":J8_0_0" index="0" speed="9.06" length="26.72" shape="1253.13,1115.59 1260.76,1115.79 1266.21,1113.09 1268.75,1107.93 1267.64,1100.76"/>
        <lane id=":J8_0_1" index="1" speed="8.13" length="21.25" shape="1253.79,1112.46 1260.62,1113.10 1264.71,1111.56 1266.06,1107.84 1264.67,1101.93"/>
    </edge>
    <edge id=":J8_2" function="internal">
        <lane id=":J8_2_0" index="0" speed="5.61" length="9.31" shape="1258.72,1104.28 1259.41,1107.03 1258.93,1108.79 1257.28,1109.56 1254.45,1109.33"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="1" type="local">
        <lane id="A0A1_0" index="0" speed="11.11" length="107.76" shape="53.69,72.48 44.12,179.81"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3" type="arterial">
        <lane id="A0B0_0" index="0" speed="16.67" length="83.62" shape="62.13,67.67 145.62,62.91"/>
        <lane id="A0B0_1" index="1" speed="16.67" length="83.62" shape="61.95,64.47 145.44,59.72"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="1" type="local">
        <lane id="A1A0_0" index="0" speed="11.11" length="107.76" shape="47.31,180.09 56.87,72.76"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="3" type="arterial">
        <lane id="A1A2_0" index="0" speed="16.67" length="89.19" shape="43.48,203.33 71.28,288.07"/>
        <lane id="A1A2_1" index="1" speed="16.67" length="89.19" shape="46.52,202.33 74.32,287.07"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="1" type="local">
        <lane id="A1B1_0" index="0" speed="11.11" length="134.96" shape="54.12,191.21 186.14,163.22"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="1" type="local">
        <lane id="A2A1_0" index="0" speed="11.11" length="89.19" shape="77.36,286.08 49.56,201.33"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="1" type="local">
        <lane id="A2A3_0" index="0" speed="11.11" length="91.32" shape="72.78,299.55 40.98,385.16"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="1" type="local">
        <lane id="A2B2_0" index="0" speed="11.11" length="82.38" shape="86.01,293.13 168.38,293.12"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="3" type="arterial">
        <lane id="A3A2_0" index="0" speed="16.67" length="91.32" shape="46.98,387.39 78.78,301.78"/>
        <lane id="A3A2_1" index="1" speed="16.67" length="91.32" shape="43.98,386.27 75.78,300.67"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="3" type="arterial">
        <lane id="A3A4_0" index="0" speed="16.67" length="127.60" shape="37.84,405.23 62.98,530.33"/>
        <lane id="A3A4_1" index="1" speed="16.67" length="127.60" shape="40.98,404.59 66.12,529.70"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="1" type="local">
        <lane id="A3B3_0" index="0" speed="11.11" length="161.26" shape="52.34,399.24 199.99,464.07"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="3" type="arterial">
        <lane id="A4A3_0" index="0" speed="16.67" length="127.60" shape="72.39,528.44 47.25,403.33"/>
        <lane id="A4A3_1" index="1" speed="16.67" length="127.60" shape="69.26,529.07 44.11,403.96"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="3" type="arterial">
        <lane id="A4A5_0" index="0" speed="16.67" length="152.36" shape="67.45,551.81 99.05,700.86"/>
        <lane id="A4A5_1" index="1" speed="16.67" length="152.36" shape="70.58,551.15 102.18,700.19"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="3" type="arterial">
        <lane id="A4B4_0" index="0" speed="16.67" length="46.98" shape="81.80,544.73 128.00,553.25"/>
        <lane id="A4B4_1" index="1" speed="16.67" length="46.98" shape="82.38,541.58 128.58,550.10"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="3" type="arterial">
        <lane id="A5A4_0" index="0" speed="16.67" length="152.36" shape="108.44,698.87 76.84,549.82"/>
        <lane id="A5A4_1" index="1" speed="16.67" length="152.36" shape="105.31,699.53 73.71,550.49"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="3" type="arterial">
        <lane id="A5A6_0" index="0" speed="16.67" length="83.25" shape="98.03,707.50 57.16,780.03"/>
        <lane id="A5A6_1" index="1" speed="16.67" length="83.25" shape="100.82,709.07 59.95,781.61"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="1" type="local">
        <lane id="A5B5_0" index="0" speed="11.11" length="73.38" shape="113.43,707.43 186.59,713.18"/>
    </edge>
    <edge id="A6A5" from="A6" to="A5" priority="1" type="local">
        <lane id="A6A5_0" index="0" speed="11.11" length="83.25" shape="62.74,783.18 103.61,710.64"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="3" type="arterial">
        <lane id="A6A7_0" index="0" speed="16.67" length="129.84" shape="47.53,799.67 -0.10,920.46"/>
        <lane id="A6A7_1" index="1" speed="16.67" length="129.84" shape="50.51,800.85 2.88,921.64"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="3" type="arterial">
        <lane id="A6B6_0" index="0" speed="16.67" length="105.44" shape="65.21,798.94 170.28,807.85"/>
        <lane id="A6B6_1" index="1" speed="16.67" length="105.44" shape="65.48,795.76 170.55,804.66"/>
    </edge>
    <edge id="A7A6" from="A7" to="A6" priority="3" type="arterial">
        <lane id="A7A6_0" index="0" speed="16.67" length="129.84" shape="8.83,923.99 56.46,803.19"/>
        <lane id="A7A6_1" index="1" speed="16.67" length="129.84" shape="5.86,922.81 53.48,802.02"/>
    </edge>
    <edge id="A7A8" from="A7" to="A8" priority="1" type="local">
        <lane id="A7A8_0" index="0" speed="11.11" length="154.48" shape="6.52,946.12 91.38,1075.20"/>
    </edge>
    <edge id="A7B7" from="A7" to="B7" priority="1" type="local">
        <lane id="A7B7_0" index="0" speed="11.11" length="109.86" shape="15.21,937.47 123.56,955.61"/>
    </edge>
    <edge id="A8A7" from="A8" to="A7" priority="3" type="arterial">
        <lane id="A8A7_0" index="0" speed="16.67" length="154.48" shape="96.73,1071.69 11.86,942.61"/>
        <lane id="A8A7_1" index="1" speed="16.67" length="154.48" shape="94.05,1073.44 9.19,944.37"/>
    </edge>
    <edge id="A8B8" from="A8" to="B8" priority="3" type="arterial">
        <lane id="A8B8_0" index="0" speed="16.67" length="37.36" shape="102.93,1083.73 140.10,1079.98"/>
        <lane id="A8B8_1" index="1" speed="16.67" length="37.36" shape="102.61,1080.55 139.78,1076.79"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3" type="arterial">
        <lane id="B0A0_0" index="0" speed="16.67" length="83.62" shape="145.07,53.33 61.59,58.08"/>
        <lane id="B0A0_1" index="1" speed="16.67" length="83.62" shape="145.26,56.52 61.77,61.28"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="3" type="arterial">
        <lane id="B0B1_0" index="0" speed="16.67" length="85.60" shape="154.57,71.58 188.29,150.26"/>
        <lane id="B0B1_1" index="1" speed="16.67" length="85.60" shape="157.51,70.32 191.23,149.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3" type="arterial">
        <lane id="B0C0_0" index="0" speed="16.67" length="127.63" shape="164.49,63.58 291.44,76.80"/>
        <lane id="B0C0_1" index="1" speed="16.67" length="127.63" shape="164.83,60.39 291.77,73.61"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="3" type="arterial">
        <lane id="B1A1_0" index="0" speed="16.67" length="134.96" shape="184.82,156.96 52.79,184.95"/>
        <lane id="B1A1_1" index="1" speed="16.67" length="134.96" shape="185.48,160.09 53.46,188.08"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="1" type="local">
        <lane id="B1B0_0" index="0" speed="11.11" length="85.60" shape="194.17,147.74 160.46,69.06"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="1" type="local">
        <lane id="B1B2_0" index="0" speed="11.11" length="114.86" shape="194.54,167.48 178.15,281.16"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="1" type="local">
        <lane id="B1C1_0" index="0" speed="11.11" length="100.96" shape="207.39,161.35 308.20,166.73"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="1" type="local">
        <lane id="B2A2_0" index="0" speed="11.11" length="82.38" shape="168.38,289.92 86.01,289.93"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="3" type="arterial">
        <lane id="B2B1_0" index="0" speed="16.67" length="114.86" shape="184.48,282.08 200.88,168.39"/>
        <lane id="B2B1_1" index="1" speed="16.67" length="114.86" shape="181.31,281.62 197.71,167.94"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="3" type="arterial">
        <lane id="B2B3_0" index="0" speed="16.67" length="154.51" shape="176.17,305.51 206.37,457.04"/>
        <lane id="B2B3_1" index="1" speed="16.67" length="154.51" shape="179.30,304.89 209.51,456.42"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="3" type="arterial">
        <lane id="B2C2_0" index="0" speed="16.67" length="78.37" shape="190.58,298.50 267.82,311.75"/>
        <lane id="B2C2_1" index="1" speed="16.67" length="78.37" shape="191.12,295.35 268.37,308.60"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="1" type="local">
        <lane id="B3A3_0" index="0" speed="11.11" length="161.26" shape="201.28,461.14 53.62,396.31"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="3" type="arterial">
        <lane id="B3B2_0" index="0" speed="16.67" length="154.51" shape="215.79,455.17 185.58,303.64"/>
        <lane id="B3B2_1" index="1" speed="16.67" length="154.51" shape="212.65,455.79 182.44,304.26"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="3" type="arterial">
        <lane id="B3B4_0" index="0" speed="16.67" length="88.16" shape="203.36,471.99 142.80,536.06"/>
        <lane id="B3B4_1" index="1" speed="16.67" length="88.16" shape="205.68,474.19 145.12,538.26"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="3" type="arterial">
        <lane id="B3C3_0" index="0" speed="16.67" length="62.93" shape="225.25,469.53 285.19,450.38"/>
        <lane id="B3C3_1" index="1" speed="16.67" length="62.93" shape="224.28,466.49 284.22,447.33"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="3" type="arterial">
        <lane id="B4A4_0" index="0" speed="16.67" length="46.98" shape="129.74,543.81 83.54,535.29"/>
        <lane id="B4A4_1" index="1" speed="16.67" length="46.98" shape="129.16,546.95 82.96,538.44"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="3" type="arterial">
        <lane id="B4B3_0" index="0" speed="16.67" length="88.16" shape="149.78,542.65 210.33,478.59"/>
        <lane id="B4B3_1" index="1" speed="16.67" length="88.16" shape="147.45,540.45 208.01,476.39"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="3" type="arterial">
        <lane id="B4B5_0" index="0" speed="16.67" length="153.94" shape="135.41,560.85 191.00,704.40"/>
        <lane id="B4B5_1" index="1" speed="16.67" length="153.94" shape="138.40,559.69 193.98,703.24"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="1" type="local">
        <lane id="B4C4_0" index="0" speed="11.11" length="137.07" shape="152.21,551.44 289.28,550.97"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="1" type="local">
        <lane id="B5A5_0" index="0" speed="11.11" length="73.38" shape="186.84,709.99 113.69,704.24"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="3" type="arterial">
        <lane id="B5B4_0" index="0" speed="16.67" length="153.94" shape="199.95,700.93 144.36,557.38"/>
        <lane id="B5B4_1" index="1" speed="16.67" length="153.94" shape="196.97,702.08 141.38,558.54"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="3" type="arterial">
        <lane id="B5B6_0" index="0" speed="16.67" length="75.15" shape="193.15,719.62 179.75,793.57"/>
        <lane id="B5B6_1" index="1" speed="16.67" length="75.15" shape="196.30,720.19 182.90,794.14"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="1" type="local">
        <lane id="B5C5_0" index="0" speed="11.11" length="66.68" shape="206.04,717.24 267.21,743.80"/>
    </edge>
    <edge id="B6A6" from="B6" to="A6" priority="3" type="arterial">
        <lane id="B6A6_0" index="0" speed="16.67" length="105.44" shape="171.09,798.29 66.02,789.38"/>
        <lane id="B6A6_1" index="1" speed="16.67" length="105.44" shape="170.82,801.48 65.75,792.57"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="1" type="local">
        <lane id="B6B5_0" index="0" speed="11.11" length="75.15" shape="186.05,794.71 199.45,720.76"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="3" type="arterial">
        <lane id="B6B7_0" index="0" speed="16.67" length="134.29" shape="174.40,814.08 132.68,941.73"/>
        <lane id="B6B7_1" index="1" speed="16.67" length="134.29" shape="177.45,815.08 135.73,942.72"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="3" type="arterial">
        <lane id="B6C6_0" index="0" speed="16.67" length="149.03" shape="191.23,811.08 336.09,846.09"/>
        <lane id="B6C6_1" index="1" speed="16.67" length="149.03" shape="191.98,807.97 336.84,842.98"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="3" type="arterial">
        <lane id="B7A7_0" index="0" speed="16.67" length="109.86" shape="124.62,949.30 16.27,931.16"/>
        <lane id="B7A7_1" index="1" speed="16.67" length="109.86" shape="124.09,952.45 15.74,934.31"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="3" type="arterial">
        <lane id="B7B6_0" index="0" speed="16.67" length="134.29" shape="141.81,944.71 183.53,817.07"/>
        <lane id="B7B6_1" index="1" speed="16.67" length="134.29" shape="138.77,943.72 180.49,816.07"/>
    </edge>
    <edge id="B7B8" from="B7" to="B8" priority="1" type="local">
        <lane id="B7B8_0" index="0" speed="11.11" length="101.16" shape="132.50,963.54 144.06,1064.04"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="1" type="local">
        <lane id="B7C7_0" index="0" speed="11.11" length="186.58" shape="146.26,956.92 332.79,952.95"/>
    </edge>
    <edge id="B8A8" from="B8" to="A8" priority="3" type="arterial">
        <lane id="B8A8_0" index="0" speed="16.67" length="37.36" shape="139.14,1070.43 101.97,1074.18"/>
        <lane id="B8A8_1" index="1" speed="16.67" length="37.36" shape="139.46,1073.61 102.29,1077.36"/>
    </edge>
    <edge id="B8B7" from="B8" to="B7" priority="3" type="arterial">
        <lane id="B8B7_0" index="0" speed="16.67" length="101.16" shape="150.42,1063.31 138.86,962.81"/>
        <lane id="B8B7_1" index="1" speed="16.67" length="101.16" shape="147.24,1063.68 135.68,963.18"/>
    </edge>
    <edge id="B8C8" from="B8" to="C8" priority="3" type="arterial">
        <lane id="B8C8_0" index="0" speed="16.67" length="200.03" shape="158.17,1077.54 355.73,1046.19"/>
        <lane id="B8C8_1" index="1" speed="16.67" length="200.03" shape="157.67,1074.38 355.23,1043.03"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3" type="arterial">
        <lane id="C0B0_0" index="0" speed="16.67" length="127.63" shape="292.43,67.25 165.49,54.03"/>
        <lane id="C0B0_1" index="1" speed="16.67" length="127.63" shape="292.10,70.43 165.16,57.21"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="3" type="arterial">
        <lane id="C0C1_0" index="0" speed="16.67" length="77.81" shape="296.72,81.85 313.17,157.91"/>
        <lane id="C0C1_1" index="1" speed="16.67" length="77.81" shape="299.85,81.18 316.30,157.23"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="3" type="arterial">
        <lane id="C0D0_0" index="0" speed="16.67" length="142.62" shape="310.91,72.75 439.39,10.82"/>
        <lane id="C0D0_1" index="1" speed="16.67" length="142.62" shape="309.52,69.86 438.00,7.94"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="1" type="local">
        <lane id="C1B1_0" index="0" speed="11.11" length="100.96" shape="308.37,163.54 207.56,158.15"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="3" type="arterial">
        <lane id="C1C0_0" index="0" speed="16.67" length="77.81" shape="322.56,155.88 306.10,79.82"/>
        <lane id="C1C0_1" index="1" speed="16.67" length="77.81" shape="319.43,156.55 302.98,80.50"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="3" type="arterial">
        <lane id="C1C2_0" index="0" speed="16.67" length="130.34" shape="312.72,172.84 276.31,297.99"/>
        <lane id="C1C2_1" index="1" speed="16.67" length="130.34" shape="315.79,173.74 279.39,298.89"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="1" type="local">
        <lane id="C1D1_0" index="0" speed="11.11" length="100.72" shape="328.59,167.80 429.19,172.88"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="3" type="arterial">
        <lane id="C2B2_0" index="0" speed="16.67" length="78.37" shape="269.45,302.29 192.20,289.04"/>
        <lane id="C2B2_1" index="1" speed="16.67" length="78.37" shape="268.91,305.44 191.66,292.19"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="1" type="local">
        <lane id="C2C1_0" index="0" speed="11.11" length="130.34" shape="282.46,299.78 318.86,174.63"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="1" type="local">
        <lane id="C2C3_0" index="0" speed="11.11" length="113.58" shape="278.46,323.00 293.08,435.63"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="3" type="arterial">
        <lane id="C2D2_0" index="0" speed="16.67" length="136.44" shape="290.18,317.76 419.46,361.37"/>
        <lane id="C2D2_1" index="1" speed="16.67" length="136.44" shape="291.20,314.73 420.48,358.34"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="1" type="local">
        <lane id="C3B3_0" index="0" speed="11.11" length="62.93" shape="283.24,444.29 223.30,463.44"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="3" type="arterial">
        <lane id="C3C2_0" index="0" speed="16.67" length="113.58" shape="299.43,434.81 284.81,322.17"/>
        <lane id="C3C2_1" index="1" speed="16.67" length="113.58" shape="296.26,435.22 281.63,322.58"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="3" type="arterial">
        <lane id="C3C4_0" index="0" speed="16.67" length="86.10" shape="291.26,454.62 294.88,540.65"/>
        <lane id="C3C4_1" index="1" speed="16.67" length="86.10" shape="294.45,454.48 298.08,540.51"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="1" type="local">
        <lane id="C3D3_0" index="0" speed="11.11" length="134.95" shape="306.45,446.88 436.01,484.61"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="1" type="local">
        <lane id="C4B4_0" index="0" speed="11.11" length="137.07" shape="289.27,547.77 152.20,548.24"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="3" type="arterial">
        <lane id="C4C3_0" index="0" speed="16.67" length="86.10" shape="304.47,540.24 300.85,454.21"/>
        <lane id="C4C3_1" index="1" speed="16.67" length="86.10" shape="301.27,540.38 297.65,454.35"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="3" type="arterial">
        <lane id="C4C5_0" index="0" speed="16.67" length="175.57" shape="294.16,559.61 276.07,734.24"/>
        <lane id="C4C5_1" index="1" speed="16.67" length="175.57" shape="297.34,559.94 279.25,734.57"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="3" type="arterial">
        <lane id="C4D4_0" index="0" speed="16.67" length="127.83" shape="307.66,555.98 432.33,584.24"/>
        <lane id="C4D4_1" index="1" speed="16.67" length="127.83" shape="308.37,552.86 433.04,581.12"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="3" type="arterial">
        <lane id="C5B5_0" index="0" speed="16.67" length="66.68" shape="269.76,737.93 208.59,711.37"/>
        <lane id="C5B5_1" index="1" speed="16.67" length="66.68" shape="268.48,740.87 207.32,714.30"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="1" type="local">
        <lane id="C5C4_0" index="0" speed="11.11" length="175.57" shape="282.43,734.90 300.53,560.27"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="3" type="arterial">
        <lane id="C5C6_0" index="0" speed="16.67" length="98.50" shape="280.78,756.93 340.69,835.11"/>
        <lane id="C5C6_1" index="1" speed="16.67" length="98.50" shape="283.32,754.98 343.23,833.16"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="1" type="local">
        <lane id="C5D5_0" index="0" speed="11.11" length="147.74" shape="288.68,745.68 426.98,693.71"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="1" type="local">
        <lane id="C6B6_0" index="0" speed="11.11" length="149.03" shape="337.59,839.87 192.73,804.86"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="1" type="local">
        <lane id="C6C5_0" index="0" speed="11.11" length="98.50" shape="345.77,831.22 285.86,753.04"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="1" type="local">
        <lane id="C6C7_0" index="0" speed="11.11" length="86.08" shape="352.10,855.49 342.14,941.00"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="1" type="local">
        <lane id="C6D6_0" index="0" speed="11.11" length="57.90" shape="364.33,843.72 418.29,822.74"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="3" type="arterial">
        <lane id="C7B7_0" index="0" speed="16.67" length="186.58" shape="332.66,946.55 146.12,950.52"/>
        <lane id="C7B7_1" index="1" speed="16.67" length="186.58" shape="332.73,949.75 146.19,953.72"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="3" type="arterial">
        <lane id="C7C6_0" index="0" speed="16.67" length="86.08" shape="348.50,941.74 358.45,856.24"/>
        <lane id="C7C6_1" index="1" speed="16.67" length="86.08" shape="345.32,941.37 355.28,855.87"/>
    </edge>
    <edge id="C7C8" from="C7" to="C8" priority="3" type="arterial">
        <lane id="C7C8_0" index="0" speed="16.67" length="71.50" shape="340.23,961.08 358.45,1030.22"/>
        <lane id="C7C8_1" index="1" speed="16.67" length="71.50" shape="343.32,960.26 361.55,1029.41"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="1" type="local">
        <lane id="C7D7_0" index="0" speed="11.11" length="83.74" shape="352.15,954.48 434.58,969.23"/>
    </edge>
    <edge id="C8B8" from="C8" to="B8" priority="3" type="arterial">
        <lane id="C8B8_0" index="0" speed="16.67" length="200.03" shape="354.23,1036.71 156.67,1068.06"/>
        <lane id="C8B8_1" index="1" speed="16.67" length="200.03" shape="354.73,1039.87 157.17,1071.22"/>
    </edge>
    <edge id="C8C7" from="C8" to="C7" priority="1" type="local">
        <lane id="C8C7_0" index="0" speed="11.11" length="71.50" shape="364.64,1028.59 346.42,959.45"/>
    </edge>
    <edge id="C8D8" from="C8" to="D8" priority="3" type="arterial">
        <lane id="C8D8_0" index="0" speed="16.67" length="109.68" shape="368.82,1047.14 462.16,1104.74"/>
        <lane id="C8D8_1" index="1" speed="16.67" length="109.68" shape="370.50,1044.42 463.84,1102.02"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="1" type="local">
        <lane id="D0C0_0" index="0" speed="11.11" length="142.62" shape="436.61,5.06 308.13,66.98"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="3" type="arterial">
        <lane id="D0D1_0" index="0" speed="16.67" length="146.89" shape="445.02,14.62 435.44,161.20"/>
        <lane id="D0D1_1" index="1" speed="16.67" length="146.89" shape="448.22,14.83 438.64,161.41"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="1" type="local">
        <lane id="D0E0_0" index="0" speed="11.11" length="150.45" shape="459.51,2.16 609.65,11.79"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="3" type="arterial">
        <lane id="D1C1_0" index="0" speed="16.67" length="100.72" shape="429.51,166.49 328.91,161.41"/>
        <lane id="D1C1_1" index="1" speed="16.67" length="100.72" shape="429.35,169.68 328.75,164.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="1" type="local">
        <lane id="D1D0_0" index="0" speed="11.11" length="146.89" shape="441.83,161.62 451.41,15.04"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="1" type="local">
        <lane id="D1D2_0" index="0" speed="11.11" length="166.09" shape="437.36,182.26 427.81,348.08"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="3" type="arterial">
        <lane id="D1E1_0" index="0" speed="16.67" length="146.25" shape="446.53,177.39 591.92,193.20"/>
        <lane id="D1E1_1" index="1" speed="16.67" length="146.25" shape="446.87,174.20 592.27,190.02"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="1" type="local">
        <lane id="D2C2_0" index="0" speed="11.11" length="136.44" shape="421.50,355.30 292.22,311.70"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="1" type="local">
        <lane id="D2D1_0" index="0" speed="11.11" length="166.09" shape="431.01,348.26 440.55,182.45"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="1" type="local">
        <lane id="D2D3_0" index="0" speed="11.11" length="106.38" shape="428.39,369.13 441.97,474.64"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="1" type="local">
        <lane id="D2E2_0" index="0" speed="11.11" length="124.15" shape="439.17,359.32 561.60,338.78"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="1" type="local">
        <lane id="D3C3_0" index="0" speed="11.11" length="134.95" shape="436.90,481.54 307.34,443.81"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="3" type="arterial">
        <lane id="D3D2_0" index="0" speed="16.67" length="106.38" shape="448.32,473.82 434.74,368.31"/>
        <lane id="D3D2_1" index="1" speed="16.67" length="106.38" shape="445.14,474.23 431.57,368.72"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="1" type="local">
        <lane id="D3D4_0" index="0" speed="11.11" length="75.86" shape="443.17,494.37 441.31,570.21"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="3" type="arterial">
        <lane id="D3E3_0" index="0" speed="16.67" length="128.93" shape="457.04,487.46 582.03,455.78"/>
        <lane id="D3E3_1" index="1" speed="16.67" length="128.93" shape="456.26,484.35 581.24,452.68"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="3" type="arterial">
        <lane id="D4C4_0" index="0" speed="16.67" length="127.83" shape="434.45,574.87 309.79,546.62"/>
        <lane id="D4C4_1" index="1" speed="16.67" length="127.83" shape="433.74,577.99 309.08,549.74"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="3" type="arterial">
        <lane id="D4D3_0" index="0" speed="16.67" length="75.86" shape="447.71,570.37 449.57,494.53"/>
        <lane id="D4D3_1" index="1" speed="16.67" length="75.86" shape="444.51,570.29 446.37,494.45"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="3" type="arterial">
        <lane id="D4D5_0" index="0" speed="16.67" length="87.13" shape="437.20,590.78 431.32,677.71"/>
        <lane id="D4D5_1" index="1" speed="16.67" length="87.13" shape="440.39,591.00 434.51,677.93"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="3" type="arterial">
        <lane id="D4E4_0" index="0" speed="16.67" length="132.72" shape="454.53,585.04 586.29,569.10"/>
        <lane id="D4E4_1" index="1" speed="16.67" length="132.72" shape="454.14,581.87 585.90,565.92"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="1" type="local">
        <lane id="D5C5_0" index="0" speed="11.11" length="147.74" shape="425.85,690.71 287.55,742.69"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="3" type="arterial">
        <lane id="D5D4_0" index="0" speed="16.67" length="87.13" shape="440.90,678.36 446.78,591.43"/>
        <lane id="D5D4_1" index="1" speed="16.67" length="87.13" shape="437.71,678.15 443.59,591.21"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="1" type="local">
        <lane id="D5D6_0" index="0" speed="11.11" length="109.98" shape="433.29,697.64 427.27,807.46"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="1" type="local">
        <lane id="D5E5_0" index="0" speed="11.11" length="168.51" shape="446.20,690.47 614.71,690.96"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="3" type="arterial">
        <lane id="D6C6_0" index="0" speed="16.67" length="57.90" shape="415.97,816.77 362.01,837.76"/>
        <lane id="D6C6_1" index="1" speed="16.67" length="57.90" shape="417.13,819.75 363.17,840.74"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="3" type="arterial">
        <lane id="D6D5_0" index="0" speed="16.67" length="109.98" shape="433.66,807.81 439.68,697.99"/>
        <lane id="D6D5_1" index="1" speed="16.67" length="109.98" shape="430.46,807.64 436.49,697.82"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="3" type="arterial">
        <lane id="D6D7_0" index="0" speed="16.67" length="128.09" shape="425.20,830.79 441.02,957.89"/>
        <lane id="D6D7_1" index="1" speed="16.67" length="128.09" shape="428.38,830.39 444.20,957.50"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="3" type="arterial">
        <lane id="D6E6_0" index="0" speed="16.67" length="109.38" shape="440.08,824.79 546.60,849.69"/>
        <lane id="D6E6_1" index="1" speed="16.67" length="109.38" shape="440.81,821.67 547.32,846.57"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="3" type="arterial">
        <lane id="D7C7_0" index="0" speed="16.67" length="83.74" shape="435.71,962.93 353.28,948.18"/>
        <lane id="D7C7_1" index="1" speed="16.67" length="83.74" shape="435.14,966.08 352.72,951.33"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="3" type="arterial">
        <lane id="D7D6_0" index="0" speed="16.67" length="128.09" shape="450.55,956.71 434.73,829.60"/>
        <lane id="D7D6_1" index="1" speed="16.67" length="128.09" shape="447.37,957.10 431.56,829.99"/>
    </edge>
    <edge id="D7D8" from="D7" to="D8" priority="1" type="local">
        <lane id="D7D8_0" index="0" speed="11.11" length="118.23" shape="447.67,979.80 470.56,1095.80"/>
    </edge>
    <edge id="D7E7" from="D7" to="E7" priority="1" type="local">
        <lane id="D7E7_0" index="0" speed="11.11" length="125.13" shape="455.92,974.89 572.76,1019.67"/>
    </edge>
    <edge id="D8C8" from="D8" to="C8" priority="1" type="local">
        <lane id="D8C8_0" index="0" speed="11.11" length="109.68" shape="465.52,1099.30 372.18,1041.70"/>
    </edge>
    <edge id="D8D7" from="D8" to="D7" priority="1" type="local">
        <lane id="D8D7_0" index="0" speed="11.11" length="118.23" shape="473.70,1095.18 450.81,979.18"/>
    </edge>
    <edge id="D8E8" from="D8" to="E8" priority="1" type="local">
        <lane id="D8E8_0" index="0" speed="11.11" length="64.65" shape="481.83,1106.60 544.98,1092.77"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="3" type="arterial">
        <lane id="E0D0_0" index="0" speed="16.67" length="150.45" shape="610.06,5.40 459.92,-4.22"/>
        <lane id="E0D0_1" index="1" speed="16.67" length="150.45" shape="609.86,8.59 459.71,-1.03"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="3" type="arterial">
        <lane id="E0E1_0" index="0" speed="16.67" length="149.63" shape="614.09,24.94 600.15,173.92"/>
        <lane id="E0E1_1" index="1" speed="16.67" length="149.63" shape="617.28,25.24 603.34,174.22"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="3" type="arterial">
        <lane id="E0F0_0" index="0" speed="16.67" length="89.23" shape="629.84,22.84 704.62,71.53"/>
        <lane id="E0F0_1" index="1" speed="16.67" length="89.23" shape="631.59,20.16 706.37,68.85"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="1" type="local">
        <lane id="E1D1_0" index="0" speed="11.11" length="146.25" shape="592.61,186.84 447.22,171.02"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="3" type="arterial">
        <lane id="E1E0_0" index="0" speed="16.67" length="149.63" shape="609.71,174.81 623.65,25.84"/>
        <lane id="E1E0_1" index="1" speed="16.67" length="149.63" shape="606.52,174.51 620.46,25.54"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="3" type="arterial">
        <lane id="E1E2_0" index="0" speed="16.67" length="124.66" shape="596.43,199.47 569.75,321.24"/>
        <lane id="E1E2_1" index="1" speed="16.67" length="124.66" shape="599.56,200.16 572.87,321.92"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="3" type="arterial">
        <lane id="E1F1_0" index="0" speed="16.67" length="92.57" shape="619.19,182.36 689.09,121.68"/>
        <lane id="E1F1_1" index="1" speed="16.67" length="92.57" shape="617.10,179.95 687.00,119.26"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="3" type="arterial">
        <lane id="E2D2_0" index="0" speed="16.67" length="124.15" shape="560.54,332.47 438.11,353.01"/>
        <lane id="E2D2_1" index="1" speed="16.67" length="124.15" shape="561.07,335.62 438.64,356.16"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="3" type="arterial">
        <lane id="E2E1_0" index="0" speed="16.67" length="124.66" shape="579.13,323.29 605.81,201.53"/>
        <lane id="E2E1_1" index="1" speed="16.67" length="124.66" shape="576.00,322.61 602.68,200.84"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="3" type="arterial">
        <lane id="E2E3_0" index="0" speed="16.67" length="97.51" shape="568.12,343.34 585.94,439.20"/>
        <lane id="E2E3_1" index="1" speed="16.67" length="97.51" shape="571.26,342.75 589.08,438.62"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="1" type="local">
        <lane id="E2F2_0" index="0" speed="11.11" length="84.48" shape="585.60,329.94 660.47,290.81"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="3" type="arterial">
        <lane id="E3D3_0" index="0" speed="16.67" length="128.93" shape="579.67,446.48 454.69,478.15"/>
        <lane id="E3D3_1" index="1" speed="16.67" length="128.93" shape="580.46,449.58 455.47,481.25"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="1" type="local">
        <lane id="E3E2_0" index="0" speed="11.11" length="97.51" shape="592.23,438.03 574.41,342.17"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="3" type="arterial">
        <lane id="E3E4_0" index="0" speed="16.67" length="93.18" shape="588.00,460.31 590.41,553.46"/>
        <lane id="E3E4_1" index="1" speed="16.67" length="93.18" shape="591.20,460.23 593.61,553.37"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="1" type="local">
        <lane id="E3F3_0" index="0" speed="11.11" length="76.27" shape="602.88,449.27 679.06,445.53"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="3" type="arterial">
        <lane id="E4D4_0" index="0" speed="16.67" length="132.72" shape="585.13,559.57 453.37,575.51"/>
        <lane id="E4D4_1" index="1" speed="16.67" length="132.72" shape="585.52,562.74 453.76,578.69"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="3" type="arterial">
        <lane id="E4E3_0" index="0" speed="16.67" length="93.18" shape="600.00,553.21 597.60,460.06"/>
        <lane id="E4E3_1" index="1" speed="16.67" length="93.18" shape="596.81,553.29 594.40,460.14"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="3" type="arterial">
        <lane id="E4E5_0" index="0" speed="16.67" length="106.91" shape="593.49,575.01 619.50,678.71"/>
        <lane id="E4E5_1" index="1" speed="16.67" length="106.91" shape="596.59,574.23 622.60,677.93"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="3" type="arterial">
        <lane id="E4F4_0" index="0" speed="16.67" length="77.13" shape="607.09,566.21 683.31,554.46"/>
        <lane id="E4F4_1" index="1" speed="16.67" length="77.13" shape="606.60,563.05 682.83,551.30"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="3" type="arterial">
        <lane id="E5D5_0" index="0" speed="16.67" length="168.51" shape="614.73,684.56 446.22,684.07"/>
        <lane id="E5D5_1" index="1" speed="16.67" length="168.51" shape="614.72,687.76 446.21,687.27"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="3" type="arterial">
        <lane id="E5E4_0" index="0" speed="16.67" length="106.91" shape="628.81,676.37 602.80,572.67"/>
        <lane id="E5E4_1" index="1" speed="16.67" length="106.91" shape="625.71,677.15 599.69,573.45"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="3" type="arterial">
        <lane id="E5E6_0" index="0" speed="16.67" length="148.37" shape="618.53,696.88 558.06,832.37"/>
        <lane id="E5E6_1" index="1" speed="16.67" length="148.37" shape="621.46,698.18 560.98,833.67"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="1" type="local">
        <lane id="E5F5_0" index="0" speed="11.11" length="79.67" shape="636.24,692.75 714.53,707.53"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="3" type="arterial">
        <lane id="E6D6_0" index="0" speed="16.67" length="109.38" shape="548.78,840.34 442.27,815.44"/>
        <lane id="E6D6_1" index="1" speed="16.67" length="109.38" shape="548.05,843.46 441.54,818.55"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="1" type="local">
        <lane id="E6E5_0" index="0" speed="11.11" length="148.37" shape="563.91,834.98 624.38,699.49"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="1" type="local">
        <lane id="E6E7_0" index="0" speed="11.11" length="157.36" shape="556.59,856.87 580.20,1012.45"/>
    </edge>
    <edge id="E6F6" from="E6" to="F6" priority="1" type="local">
        <lane id="E6F6_0" index="0" speed="11.11" length="124.86" shape="569.16,846.39 691.82,823.05"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="1" type="local">
        <lane id="E7D7_0" index="0" speed="11.11" length="125.13" shape="573.90,1016.69 457.06,971.90"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="1" type="local">
        <lane id="E7E6_0" index="0" speed="11.11" length="157.36" shape="583.37,1011.97 559.75,856.39"/>
    </edge>
    <edge id="E7E8" from="E7" to="E8" priority="3" type="arterial">
        <lane id="E7E8_0" index="0" speed="16.67" length="54.75" shape="575.68,1026.90 552.49,1076.50"/>
        <lane id="E7E8_1" index="1" speed="16.67" length="54.75" shape="578.57,1028.26 555.39,1077.86"/>
    </edge>
    <edge id="E7F7" from="E7" to="F7" priority="1" type="local">
        <lane id="E7F7_0" index="0" speed="11.11" length="146.76" shape="591.73,1016.62 701.48,919.19"/>
    </edge>
    <edge id="E8D8" from="E8" to="D8" priority="3" type="arterial">
        <lane id="E8D8_0" index="0" speed="16.67" length="64.65" shape="543.61,1086.51 480.46,1100.35"/>
        <lane id="E8D8_1" index="1" speed="16.67" length="64.65" shape="544.29,1089.64 481.14,1103.48"/>
    </edge>
    <edge id="E8E7" from="E8" to="E7" priority="1" type="local">
        <lane id="E8E7_0" index="0" speed="11.11" length="54.75" shape="558.28,1079.21 581.47,1029.61"/>
    </edge>
    <edge id="E8F8" from="E8" to="F8" priority="1" type="local">
        <lane id="E8F8_0" index="0" speed="11.11" length="113.06" shape="561.73,1091.66 674.70,1096.05"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="3" type="arterial">
        <lane id="F0E0_0" index="0" speed="16.67" length="89.23" shape="709.86,63.48 635.08,14.80"/>
        <lane id="F0E0_1" index="1" speed="16.67" length="89.23" shape="708.12,66.16 633.33,17.48"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="3" type="arterial">
        <lane id="F0F1_0" index="0" speed="16.67" length="13.17" shape="706.79,79.25 702.18,91.59"/>
        <lane id="F0F1_1" index="1" speed="16.67" length="13.17" shape="709.78,80.37 705.17,92.71"/>
    </edge>
    <edge id="F0G0" from="F0" to="G0" priority="3" type="arterial">
        <lane id="F0G0_0" index="0" speed="16.67" length="84.86" shape="726.83,80.25 809.19,100.67"/>
        <lane id="F0G0_1" index="1" speed="16.67" length="84.86" shape="727.60,77.14 809.96,97.56"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="1" type="local">
        <lane id="F1E1_0" index="0" speed="11.11" length="92.57" shape="684.90,116.85 615.00,177.53"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="3" type="arterial">
        <lane id="F1F0_0" index="0" speed="16.67" length="13.17" shape="711.17,94.95 715.78,82.61"/>
        <lane id="F1F0_1" index="1" speed="16.67" length="13.17" shape="708.17,93.83 712.78,81.49"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="3" type="arterial">
        <lane id="F1F2_0" index="0" speed="16.67" length="155.63" shape="693.98,124.50 664.82,277.36"/>
        <lane id="F1F2_1" index="1" speed="16.67" length="155.63" shape="697.13,125.10 667.96,277.96"/>
    </edge>
    <edge id="F1G1" from="F1" to="G1" priority="1" type="local">
        <lane id="F1G1_0" index="0" speed="11.11" length="126.97" shape="712.75,108.11 833.84,146.29"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="1" type="local">
        <lane id="F2E2_0" index="0" speed="11.11" length="84.48" shape="658.98,287.97 584.12,327.11"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="3" type="arterial">
        <lane id="F2F1_0" index="0" speed="16.67" length="155.63" shape="674.25,279.16 703.41,126.30"/>
        <lane id="F2F1_1" index="1" speed="16.67" length="155.63" shape="671.10,278.56 700.27,125.70"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="1" type="local">
        <lane id="F2F3_0" index="0" speed="11.11" length="136.96" shape="668.06,297.13 683.79,433.19"/>
    </edge>
    <edge id="F2G2" from="F2" to="G2" priority="3" type="arterial">
        <lane id="F2G2_0" index="0" speed="16.67" length="143.27" shape="676.93,292.14 815.59,328.17"/>
        <lane id="F2G2_1" index="1" speed="16.67" length="143.27" shape="677.73,289.04 816.40,325.07"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="3" type="arterial">
        <lane id="F3E3_0" index="0" speed="16.67" length="76.27" shape="678.74,439.14 602.57,442.88"/>
        <lane id="F3E3_1" index="1" speed="16.67" length="76.27" shape="678.90,442.34 602.73,446.08"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="1" type="local">
        <lane id="F3F2_0" index="0" speed="11.11" length="136.96" shape="686.97,432.82 671.24,296.77"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="1" type="local">
        <lane id="F3F4_0" index="0" speed="11.11" length="85.51" shape="685.29,454.62 687.50,540.10"/>
    </edge>
    <edge id="F3G3" from="F3" to="G3" priority="3" type="arterial">
        <lane id="F3G3_0" index="0" speed="16.67" length="113.60" shape="697.28,449.08 810.63,456.63"/>
        <lane id="F3G3_1" index="1" speed="16.67" length="113.60" shape="697.49,445.89 810.84,453.44"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="1" type="local">
        <lane id="F4E4_0" index="0" speed="11.11" length="77.13" shape="682.34,548.14 606.11,559.89"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="3" type="arterial">
        <lane id="F4F3_0" index="0" speed="16.67" length="85.51" shape="693.90,539.93 691.68,454.45"/>
        <lane id="F4F3_1" index="1" speed="16.67" length="85.51" shape="690.70,540.01 688.48,454.54"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="1" type="local">
        <lane id="F4F5_0" index="0" speed="11.11" length="143.04" shape="690.23,560.04 721.59,699.60"/>
    </edge>
    <edge id="F4G4" from="F4" to="G4" priority="1" type="local">
        <lane id="F4G4_0" index="0" speed="11.11" length="150.97" shape="701.45,554.01 846.01,597.55"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="1" type="local">
        <lane id="F5E5_0" index="0" speed="11.11" length="79.67" shape="715.12,704.39 636.83,689.60"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="3" type="arterial">
        <lane id="F5F4_0" index="0" speed="16.67" length="143.04" shape="727.84,698.20 696.48,558.64"/>
        <lane id="F5F4_1" index="1" speed="16.67" length="143.04" shape="724.72,698.90 693.36,559.34"/>
    </edge>
    <edge id="F5F6" from="F5" to="F6" priority="3" type="arterial">
        <lane id="F5F6_0" index="0" speed="16.67" length="93.96" shape="718.91,714.09 699.80,806.08"/>
        <lane id="F5F6_1" index="1" speed="16.67" length="93.96" shape="722.04,714.74 702.93,806.73"/>
    </edge>
    <edge id="F5G5" from="F5" to="G5" priority="1" type="local">
        <lane id="F5G5_0" index="0" speed="11.11" length="97.94" shape="735.32,708.29 832.58,696.72"/>
    </edge>
    <edge id="F6E6" from="F6" to="E6" priority="3" type="arterial">
        <lane id="F6E6_0" index="0" speed="16.67" length="124.86" shape="690.63,816.76 567.97,840.11"/>
        <lane id="F6E6_1" index="1" speed="16.67" length="124.86" shape="691.22,819.90 568.56,843.25"/>
    </edge>
    <edge id="F6F5" from="F6" to="F5" priority="3" type="arterial">
        <lane id="F6F5_0" index="0" speed="16.67" length="93.96" shape="709.20,808.03 728.31,716.04"/>
        <lane id="F6F5_1" index="1" speed="16.67" length="93.96" shape="706.06,807.38 725.18,715.39"/>
    </edge>
    <edge id="F6F7" from="F6" to="F7" priority="3" type="arterial">
        <lane id="F6F7_0" index="0" speed="16.67" length="75.95" shape="698.18,827.62 708.53,902.86"/>
        <lane id="F6F7_1" index="1" speed="16.67" length="75.95" shape="701.35,827.18 711.70,902.42"/>
    </edge>
    <edge id="F6G6" from="F6" to="G6" priority="1" type="local">
        <lane id="F6G6_0" index="0" speed="11.11" length="149.15" shape="714.72,819.84 863.14,805.15"/>
    </edge>
    <edge id="F7E7" from="F7" to="E7" priority="1" type="local">
        <lane id="F7E7_0" index="0" speed="11.11" length="146.76" shape="699.35,916.80 589.60,1014.23"/>
    </edge>
    <edge id="F7F6" from="F7" to="F6" priority="3" type="arterial">
        <lane id="F7F6_0" index="0" speed="16.67" length="75.95" shape="718.04,901.55 707.69,826.31"/>
        <lane id="F7F6_1" index="1" speed="16.67" length="75.95" shape="714.87,901.99 704.52,826.75"/>
    </edge>
    <edge id="F7F8" from="F7" to="F8" priority="3" type="arterial">
        <lane id="F7F8_0" index="0" speed="16.67" length="164.53" shape="706.50,921.93 681.21,1084.51"/>
        <lane id="F7F8_1" index="1" speed="16.67" length="164.53" shape="709.66,922.43 684.37,1085.00"/>
    </edge>
    <edge id="F7G7" from="F7" to="G7" priority="1" type="local">
        <lane id="F7G7_0" index="0" speed="11.11" length="77.37" shape="722.00,911.27 793.34,941.22"/>
    </edge>
    <edge id="F8E8" from="F8" to="E8" priority="3" type="arterial">
        <lane id="F8E8_0" index="0" speed="16.67" length="113.06" shape="674.95,1089.66 561.98,1085.27"/>
        <lane id="F8E8_1" index="1" speed="16.67" length="113.06" shape="674.83,1092.85 561.85,1088.47"/>
    </edge>
    <edge id="F8F7" from="F8" to="F7" priority="1" type="local">
        <lane id="F8F7_0" index="0" speed="11.11" length="164.53" shape="687.53,1085.49 712.82,922.92"/>
    </edge>
    <edge id="F8G8" from="F8" to="G8" priority="1" type="local">
        <lane id="F8G8_0" index="0" speed="11.11" length="104.82" shape="691.60,1097.21 795.81,1108.48"/>
    </edge>
    <edge id="G0F0" from="G0" to="F0" priority="1" type="local">
        <lane id="G0F0_0" index="0" speed="11.11" length="84.86" shape="810.73,94.46 728.37,74.03"/>
    </edge>
    <edge id="G0G1" from="G0" to="G1" priority="1" type="local">
        <lane id="G0G1_0" index="0" speed="11.11" length="29.37" shape="825.72,109.68 839.59,135.58"/>
    </edge>
    <edge id="G0H0" from="G0" to="H0" priority="3" type="arterial">
        <lane id="G0H0_0" index="0" speed="16.67" length="148.18" shape="831.58,101.40 975.66,66.76"/>
        <lane id="G0H0_1" index="1" speed="16.67" length="148.18" shape="830.83,98.29 974.91,63.65"/>
    </edge>
    <edge id="G1F1" from="G1" to="F1" priority="3" type="arterial">
        <lane id="G1F1_0" index="0" speed="16.67" length="126.97" shape="835.77,140.18 714.67,102.01"/>
        <lane id="G1F1_1" index="1" speed="16.67" length="126.97" shape="834.80,143.24 713.71,105.06"/>
    </edge>
    <edge id="G1G0" from="G1" to="G0" priority="1" type="local">
        <lane id="G1G0_0" index="0" speed="11.11" length="29.37" shape="842.41,134.07 828.54,108.17"/>
    </edge>
    <edge id="G1G2" from="G1" to="G2" priority="1" type="local">
        <lane id="G1G2_0" index="0" speed="11.11" length="156.68" shape="845.71,159.48 824.04,314.65"/>
    </edge>
    <edge id="G1H1" from="G1" to="H1" priority="3" type="arterial">
        <lane id="G1H1_0" index="0" speed="16.67" length="88.66" shape="855.23,155.27 942.67,169.95"/>
        <lane id="G1H1_1" index="1" speed="16.67" length="88.66" shape="855.76,152.11 943.20,166.80"/>
    </edge>
    <edge id="G2F2" from="G2" to="F2" priority="1" type="local">
        <lane id="G2F2_0" index="0" speed="11.11" length="143.27" shape="817.20,321.97 678.54,285.95"/>
    </edge>
    <edge id="G2G1" from="G2" to="G1" priority="1" type="local">
        <lane id="G2G1_0" index="0" speed="11.11" length="156.68" shape="827.21,315.09 848.88,159.92"/>
    </edge>
    <edge id="G2G3" from="G2" to="G3" priority="1" type="local">
        <lane id="G2G3_0" index="0" speed="11.11" length="106.72" shape="822.19,335.21 818.23,441.86"/>
    </edge>
    <edge id="G2H2" from="G2" to="H2" priority="1" type="local">
        <lane id="G2H2_0" index="0" speed="11.11" length="142.23" shape="831.72,327.52 973.66,336.57"/>
    </edge>
    <edge id="G3F3" from="G3" to="F3" priority="3" type="arterial">
        <lane id="G3F3_0" index="0" speed="16.67" length="113.60" shape="811.27,447.05 697.92,439.50"/>
        <lane id="G3F3_1" index="1" speed="16.67" length="113.60" shape="811.06,450.25 697.70,442.70"/>
    </edge>
    <edge id="G3G2" from="G3" to="G2" priority="1" type="local">
        <lane id="G3G2_0" index="0" speed="11.11" length="106.72" shape="821.43,441.98 825.38,335.33"/>
    </edge>
    <edge id="G3G4" from="G3" to="G4" priority="3" type="arterial">
        <lane id="G3G4_0" index="0" speed="16.67" length="127.70" shape="817.72,463.91 852.60,586.75"/>
        <lane id="G3G4_1" index="1" speed="16.67" length="127.70" shape="820.79,463.04 855.67,585.88"/>
    </edge>
    <edge id="G3H3" from="G3" to="H3" priority="3" type="arterial">
        <lane id="G3H3_0" index="0" speed="16.67" length="128.74" shape="828.44,455.32 954.08,427.23"/>
        <lane id="G3H3_1" index="1" speed="16.67" length="128.74" shape="827.74,452.19 953.38,424.11"/>
    </edge>
    <edge id="G4F4" from="G4" to="F4" priority="3" type="arterial">
        <lane id="G4F4_0" index="0" speed="16.67" length="150.97" shape="847.86,591.42 703.30,547.88"/>
        <lane id="G4F4_1" index="1" speed="16.67" length="150.97" shape="846.94,594.48 702.38,550.94"/>
    </edge>
    <edge id="G4G3" from="G4" to="G3" priority="1" type="local">
        <lane id="G4G3_0" index="0" speed="11.11" length="127.70" shape="858.75,585.01 823.87,462.16"/>
    </edge>
    <edge id="G4G5" from="G4" to="G5" priority="1" type="local">
        <lane id="G4G5_0" index="0" speed="11.11" length="76.22" shape="857.69,609.56 839.91,683.67"/>
    </edge>
    <edge id="G4H4" from="G4" to="H4" priority="3" type="arterial">
        <lane id="G4H4_0" index="0" speed="16.67" length="114.72" shape="871.14,601.19 974.31,551.00"/>
        <lane id="G4H4_1" index="1" speed="16.67" length="114.72" shape="869.74,598.31 972.91,548.12"/>
    </edge>
    <edge id="G5F5" from="G5" to="F5" priority="1" type="local">
        <lane id="G5F5_0" index="0" speed="11.11" length="97.94" shape="832.20,693.54 734.94,705.12"/>
    </edge>
    <edge id="G5G4" from="G5" to="G4" priority="1" type="local">
        <lane id="G5G4_0" index="0" speed="11.11" length="76.22" shape="843.02,684.42 860.80,610.30"/>
    </edge>
    <edge id="G5G6" from="G5" to="G6" priority="1" type="local">
        <lane id="G5G6_0" index="0" speed="11.11" length="87.61" shape="841.83,708.74 867.96,792.37"/>
    </edge>
    <edge id="G5H5" from="G5" to="H5" priority="3" type="arterial">
        <lane id="G5H5_0" index="0" speed="16.67" length="113.65" shape="852.49,701.68 964.29,722.10"/>
        <lane id="G5H5_1" index="1" speed="16.67" length="113.65" shape="853.07,698.54 964.86,718.96"/>
    </edge>
    <edge id="G6F6" from="G6" to="F6" priority="3" type="arterial">
        <lane id="G6F6_0" index="0" speed="16.67" length="149.15" shape="862.51,798.78 714.09,813.47"/>
        <lane id="G6F6_1" index="1" speed="16.67" length="149.15" shape="862.82,801.96 714.40,816.66"/>
    </edge>
    <edge id="G6G5" from="G6" to="G5" priority="3" type="arterial">
        <lane id="G6G5_0" index="0" speed="16.67" length="87.61" shape="874.07,790.46 847.93,706.83"/>
        <lane id="G6G5_1" index="1" speed="16.67" length="87.61" shape="871.02,791.41 844.88,707.79"/>
    </edge>
    <edge id="G6G7" from="G6" to="G7" priority="1" type="local">
        <lane id="G6G7_0" index="0" speed="11.11" length="135.84" shape="866.86,810.63 804.37,931.25"/>
    </edge>
    <edge id="G6H6" from="G6" to="H6" priority="1" type="local">
        <lane id="G6H6_0" index="0" speed="11.11" length="34.74" shape="882.10,805.87 916.30,812.00"/>
    </edge>
    <edge id="G7F7" from="G7" to="F7" priority="1" type="local">
        <lane id="G7F7_0" index="0" speed="11.11" length="77.37" shape="794.58,938.27 723.24,908.32"/>
    </edge>
    <edge id="G7G6" from="G7" to="G6" priority="3" type="arterial">
        <lane id="G7G6_0" index="0" speed="16.67" length="135.84" shape="810.05,934.19 872.54,813.58"/>
        <lane id="G7G6_1" index="1" speed="16.67" length="135.84" shape="807.21,932.72 869.70,812.11"/>
    </edge>
    <edge id="G7G8" from="G7" to="G8" priority="1" type="local">
        <lane id="G7G8_0" index="0" speed="11.11" length="142.13" shape="799.02,955.18 801.77,1097.29"/>
    </edge>
    <edge id="G7H7" from="G7" to="H7" priority="3" type="arterial">
        <lane id="G7H7_0" index="0" speed="16.67" length="95.93" shape="811.23,950.62 903.29,977.57"/>
        <lane id="G7H7_1" index="1" speed="16.67" length="95.93" shape="812.12,947.55 904.19,974.49"/>
    </edge>
    <edge id="G8F8" from="G8" to="F8" priority="1" type="local">
        <lane id="G8F8_0" index="0" speed="11.11" length="104.82" shape="796.15,1105.30 691.94,1094.03"/>
    </edge>
    <edge id="G8G7" from="G8" to="G7" priority="3" type="arterial">
        <lane id="G8G7_0" index="0" speed="16.67" length="142.13" shape="808.17,1097.16 805.42,955.06"/>
        <lane id="G8G7_1" index="1" speed="16.67" length="142.13" shape="804.97,1097.23 802.22,955.12"/>
    </edge>
    <edge id="G8H8" from="G8" to="H8" priority="1" type="local">
        <lane id="G8H8_0" index="0" speed="11.11" length="135.66" shape="814.06,1109.02 949.67,1105.24"/>
    </edge>
    <edge id="H0G0" from="H0" to="G0" priority="3" type="arterial">
        <lane id="H0G0_0" index="0" speed="16.67" length="148.18" shape="973.42,57.43 829.34,92.06"/>
        <lane id="H0G0_1" index="1" speed="16.67" length="148.18" shape="974.17,60.54 830.09,95.18"/>
    </edge>
    <edge id="H0H1" from="H0" to="H1" priority="3" type="arterial">
        <lane id="H0H1_0" index="0" speed="16.67" length="87.50" shape="980.17,71.69 952.34,154.64"/>
        <lane id="H0H1_1" index="1" speed="16.67" length="87.50" shape="983.20,72.70 955.37,155.66"/>
    </edge>
    <edge id="H0I0" from="H0" to="I0" priority="3" type="arterial">
        <lane id="H0I0_0" index="0" speed="16.67" length="103.59" shape="998.15,65.30 1099.19,88.14"/>
        <lane id="H0I0_1" index="1" speed="16.67" length="103.59" shape="998.86,62.18 1099.90,85.02"/>
    </edge>
    <edge id="H1G1" from="H1" to="G1" priority="1" type="local">
        <lane id="H1G1_0" index="0" speed="11.11" length="88.66" shape="943.73,163.64 856.29,148.95"/>
    </edge>
    <edge id="H1H0" from="H1" to="H0" priority="3" type="arterial">
        <lane id="H1H0_0" index="0" speed="16.67" length="87.50" shape="961.44,157.69 989.27,74.74"/>
        <lane id="H1H0_1" index="1" speed="16.67" length="87.50" shape="958.41,156.67 986.24,73.72"/>
    </edge>
    <edge id="H1H2" from="H1" to="H2" priority="3" type="arterial">
        <lane id="H1H2_0" index="0" speed="16.67" length="150.99" shape="950.25,176.37 978.97,324.60"/>
        <lane id="H1H2_1" index="1" speed="16.67" length="150.99" shape="953.39,175.76 982.11,324.00"/>
    </edge>
    <edge id="H1I1" from="H1" to="I1" priority="1" type="local">
        <lane id="H1I1_0" index="0" speed="11.11" length="115.48" shape="964.07,170.61 1077.39,192.84"/>
    </edge>
    <edge id="H2G2" from="H2" to="G2" priority="3" type="arterial">
        <lane id="H2G2_0" index="0" speed="16.67" length="142.23" shape="974.07,330.18 832.13,321.13"/>
        <lane id="H2G2_1" index="1" speed="16.67" length="142.23" shape="973.86,333.37 831.93,324.32"/>
    </edge>
    <edge id="H2H1" from="H2" to="H1" priority="1" type="local">
        <lane id="H2H1_0" index="0" speed="11.11" length="150.99" shape="985.25,323.39 956.54,175.16"/>
    </edge>
    <edge id="H2H3" from="H2" to="H3" priority="1" type="local">
        <lane id="H2H3_0" index="0" speed="11.11" length="70.98" shape="982.15,342.98 961.51,410.89"/>
    </edge>
    <edge id="H2I2" from="H2" to="I2" priority="1" type="local">
        <lane id="H2I2_0" index="0" speed="11.11" length="104.34" shape="993.58,335.70 1095.39,312.90"/>
    </edge>
    <edge id="H3G3" from="H3" to="G3" priority="1" type="local">
        <lane id="H3G3_0" index="0" speed="11.11" length="128.74" shape="952.68,420.98 827.04,449.07"/>
    </edge>
    <edge id="H3H2" from="H3" to="H2" priority="1" type="local">
        <lane id="H3H2_0" index="0" speed="11.11" length="70.98" shape="964.57,411.82 985.21,343.91"/>
    </edge>
    <edge id="H3H4" from="H3" to="H4" priority="1" type="local">
        <lane id="H3H4_0" index="0" speed="11.11" length="97.80" shape="961.54,435.30 981.95,530.94"/>
    </edge>
    <edge id="H3I3" from="H3" to="I3" priority="3" type="arterial">
        <lane id="H3I3_0" index="0" speed="16.67" length="125.57" shape="969.71,430.58 1084.07,482.42"/>
        <lane id="H3I3_1" index="1" speed="16.67" length="125.57" shape="971.03,427.66 1085.39,479.50"/>
    </edge>
    <edge id="H4G4" from="H4" to="G4" priority="3" type="arterial">
        <lane id="H4G4_0" index="0" speed="16.67" length="114.72" shape="970.11,542.37 866.94,592.55"/>
        <lane id="H4G4_1" index="1" speed="16.67" length="114.72" shape="971.51,545.25 868.34,595.43"/>
    </edge>
    <edge id="H4H3" from="H4" to="H3" priority="1" type="local">
        <lane id="H4H3_0" index="0" speed="11.11" length="97.80" shape="985.08,530.27 964.67,434.63"/>
    </edge>
    <edge id="H4H5" from="H4" to="H5" priority="3" type="arterial">
        <lane id="H4H5_0" index="0" speed="16.67" length="153.33" shape="980.00,554.77 972.04,707.89"/>
        <lane id="H4H5_1" index="1" speed="16.67" length="153.33" shape="983.19,554.93 975.24,708.06"/>
    </edge>
    <edge id="H4I4" from="H4" to="I4" priority="3" type="arterial">
        <lane id="H4I4_0" index="0" speed="16.67" length="100.34" shape="995.68,551.45 1082.95,600.98"/>
        <lane id="H4I4_1" index="1" speed="16.67" length="100.34" shape="997.26,548.67 1084.53,598.20"/>
    </edge>
    <edge id="H5G5" from="H5" to="G5" priority="3" type="arterial">
        <lane id="H5G5_0" index="0" speed="16.67" length="113.65" shape="966.01,712.66 854.22,692.24"/>
        <lane id="H5G5_1" index="1" speed="16.67" length="113.65" shape="965.44,715.81 853.64,695.39"/>
    </edge>
    <edge id="H5H4" from="H5" to="H4" priority="3" type="arterial">
        <lane id="H5H4_0" index="0" speed="16.67" length="153.33" shape="981.63,708.39 989.58,555.27"/>
        <lane id="H5H4_1" index="1" speed="16.67" length="153.33" shape="978.43,708.23 986.39,555.10"/>
    </edge>
    <edge id="H5H6" from="H5" to="H6" priority="1" type="local">
        <lane id="H5H6_0" index="0" speed="11.11" length="84.75" shape="968.93,728.95 926.75,802.46"/>
    </edge>
    <edge id="H5I5" from="H5" to="I5" priority="1" type="local">
        <lane id="H5I5_0" index="0" speed="11.11" length="79.33" shape="986.57,721.52 1065.80,725.40"/>
    </edge>
    <edge id="H6G6" from="H6" to="G6" priority="3" type="arterial">
        <lane id="H6G6_0" index="0" speed="16.67" length="34.74" shape="917.43,805.70 883.23,799.57"/>
        <lane id="H6G6_1" index="1" speed="16.67" length="34.74" shape="916.87,808.85 882.67,802.72"/>
    </edge>
    <edge id="H6H5" from="H6" to="H5" priority="1" type="local">
        <lane id="H6H5_0" index="0" speed="11.11" length="84.75" shape="929.52,804.05 971.70,730.55"/>
    </edge>
    <edge id="H6H7" from="H6" to="H7" priority="1" type="local">
        <lane id="H6H7_0" index="0" speed="11.11" length="145.12" shape="921.25,819.22 912.12,964.05"/>
    </edge>
    <edge id="H6I6" from="H6" to="I6" priority="1" type="local">
        <lane id="H6I6_0" index="0" speed="11.11" length="124.07" shape="931.21,814.94 1052.59,840.65"/>
    </edge>
    <edge id="H7G7" from="H7" to="G7" priority="3" type="arterial">
        <lane id="H7G7_0" index="0" speed="16.67" length="95.93" shape="905.99,968.35 813.92,941.41"/>
        <lane id="H7G7_1" index="1" speed="16.67" length="95.93" shape="905.09,971.42 813.02,944.48"/>
    </edge>
    <edge id="H7H6" from="H7" to="H6" priority="1" type="local">
        <lane id="H7H6_0" index="0" speed="11.11" length="145.12" shape="915.32,964.25 924.44,819.42"/>
    </edge>
    <edge id="H7H8" from="H7" to="H8" priority="1" type="local">
        <lane id="H7H8_0" index="0" speed="11.11" length="114.64" shape="914.75,984.97 953.60,1092.83"/>
    </edge>
    <edge id="H7I7" from="H7" to="I7" priority="1" type="local">
        <lane id="H7I7_0" index="0" speed="11.11" length="162.06" shape="921.63,977.19 1083.65,980.65"/>
    </edge>
    <edge id="H8G8" from="H8" to="G8" priority="3" type="arterial">
        <lane id="H8G8_0" index="0" speed="16.67" length="135.66" shape="949.50,1098.85 813.89,1102.62"/>
        <lane id="H8G8_1" index="1" speed="16.67" length="135.66" shape="949.58,1102.04 813.98,1105.82"/>
    </edge>
    <edge id="H8H7" from="H8" to="H7" priority="1" type="local">
        <lane id="H8H7_0" index="0" speed="11.11" length="114.64" shape="956.61,1091.74 917.76,983.89"/>
    </edge>
    <edge id="H8I8" from="H8" to="I8" priority="1" type="local">
        <lane id="H8I8_0" index="0" speed="11.11" length="117.75" shape="965.56,1103.73 1081.06,1080.80"/>
    </edge>
    <edge id="I0H0" from="I0" to="H0" priority="1" type="local">
        <lane id="I0H0_0" index="0" speed="11.11" length="103.59" shape="1100.60,81.90 999.56,59.06"/>
    </edge>
    <edge id="I0I1" from="I0" to="I1" priority="3" type="arterial">
        <lane id="I0I1_0" index="0" speed="16.67" length="89.28" shape="1103.61,94.80 1085.24,182.17"/>
        <lane id="I0I1_1" index="1" speed="16.67" length="89.28" shape="1106.74,95.45 1088.38,182.83"/>
    </edge>
    <edge id="I0J0" from="I0" to="J0" priority="1" type="local">
        <lane id="I0J0_0" index="0" speed="11.11" length="100.83" shape="1116.18,85.01 1208.77,45.09"/>
    </edge>
    <edge id="I1H1" from="I1" to="H1" priority="3" type="arterial">
        <lane id="I1H1_0" index="0" speed="16.67" length="115.48" shape="1078.62,186.55 965.30,164.33"/>
        <lane id="I1H1_1" index="1" speed="16.67" length="115.48" shape="1078.01,189.70 964.69,167.47"/>
    </edge>
    <edge id="I1I0" from="I1" to="I0" priority="1" type="local">
        <lane id="I1I0_0" index="0" speed="11.11" length="89.28" shape="1091.51,183.49 1109.87,96.11"/>
    </edge>
    <edge id="I1I2" from="I1" to="I2" priority="3" type="arterial">
        <lane id="I1I2_0" index="0" speed="16.67" length="100.56" shape="1084.03,200.52 1098.55,300.02"/>
        <lane id="I1I2_1" index="1" speed="16.67" length="100.56" shape="1087.20,200.05 1101.72,299.56"/>
    </edge>
    <edge id="I1J1" from="I1" to="J1" priority="1" type="local">
        <lane id="I1J1_0" index="0" speed="11.11" length="151.83" shape="1097.47,191.58 1240.84,141.59"/>
    </edge>
    <edge id="I2H2" from="I2" to="H2" priority="3" type="arterial">
        <lane id="I2H2_0" index="0" speed="16.67" length="104.34" shape="1094.00,306.66 992.18,329.45"/>
        <lane id="I2H2_1" index="1" speed="16.67" length="104.34" shape="1094.70,309.78 992.88,332.57"/>
    </edge>
    <edge id="I2I1" from="I2" to="I1" priority="1" type="local">
        <lane id="I2I1_0" index="0" speed="11.11" length="100.56" shape="1104.89,299.10 1090.36,199.59"/>
    </edge>
    <edge id="I2I3" from="I2" to="I3" priority="1" type="local">
        <lane id="I2I3_0" index="0" speed="11.11" length="148.79" shape="1102.57,319.37 1094.27,467.93"/>
    </edge>
    <edge id="I2J2" from="I2" to="J2" priority="3" type="arterial">
        <lane id="I2J2_0" index="0" speed="16.67" length="102.00" shape="1111.62,314.15 1213.59,316.77"/>
        <lane id="I2J2_1" index="1" speed="16.67" length="102.00" shape="1111.71,310.95 1213.68,313.57"/>
    </edge>
    <edge id="I3H3" from="I3" to="H3" priority="3" type="arterial">
        <lane id="I3H3_0" index="0" speed="16.67" length="125.57" shape="1088.03,473.68 973.67,421.83"/>
        <lane id="I3H3_1" index="1" speed="16.67" length="125.57" shape="1086.71,476.59 972.35,424.75"/>
    </edge>
    <edge id="I3I2" from="I3" to="I2" priority="1" type="local">
        <lane id="I3I2_0" index="0" speed="11.11" length="148.79" shape="1097.47,468.10 1105.76,319.55"/>
    </edge>
    <edge id="I3I4" from="I3" to="I4" priority="3" type="arterial">
        <lane id="I3I4_0" index="0" speed="16.67" length="101.71" shape="1090.40,490.27 1091.92,591.97"/>
        <lane id="I3I4_1" index="1" speed="16.67" length="101.71" shape="1093.60,490.22 1095.12,591.92"/>
    </edge>
    <edge id="I3J3" from="I3" to="J3" priority="1" type="local">
        <lane id="I3J3_0" index="0" speed="11.11" length="156.41" shape="1106.50,476.81 1238.67,393.17"/>
    </edge>
    <edge id="I4H4" from="I4" to="H4" priority="1" type="local">
        <lane id="I4H4_0" index="0" speed="11.11" length="100.34" shape="1086.11,595.41 998.84,545.89"/>
    </edge>
    <edge id="I4I3" from="I4" to="I3" priority="1" type="local">
        <lane id="I4I3_0" index="0" speed="11.11" length="101.71" shape="1098.32,591.88 1096.80,490.17"/>
    </edge>
    <edge id="I4I5" from="I4" to="I5" priority="3" type="arterial">
        <lane id="I4I5_0" index="0" speed="16.67" length="106.43" shape="1090.75,610.93 1073.04,715.88"/>
        <lane id="I4I5_1" index="1" speed="16.67" length="106.43" shape="1093.90,611.47 1076.19,716.41"/>
    </edge>
    <edge id="I4J4" from="I4" to="J4" priority="1" type="local">
        <lane id="I4J4_0" index="0" speed="11.11" length="153.62" shape="1106.55,602.42 1254.87,562.43"/>
    </edge>
    <edge id="I5H5" from="I5" to="H5" priority="1" type="local">
        <lane id="I5H5_0" index="0" speed="11.11" length="79.33" shape="1065.96,722.20 986.73,718.32"/>
    </edge>
    <edge id="I5I4" from="I5" to="I4" priority="3" type="arterial">
        <lane id="I5I4_0" index="0" speed="16.67" length="106.43" shape="1082.50,717.48 1100.21,612.53"/>
        <lane id="I5I4_1" index="1" speed="16.67" length="106.43" shape="1079.35,716.94 1097.06,612.00"/>
    </edge>
    <edge id="I5I6" from="I5" to="I6" priority="3" type="arterial">
        <lane id="I5I6_0" index="0" speed="16.67" length="98.99" shape="1070.87,731.35 1059.89,829.72"/>
        <lane id="I5I6_1" index="1" speed="16.67" length="98.99" shape="1074.05,731.70 1063.07,830.08"/>
    </edge>
    <edge id="I5J5" from="I5" to="J5" priority="1" type="local">
        <lane id="I5J5_0" index="0" speed="11.11" length="95.04" shape="1087.00,726.80 1181.72,734.69"/>
    </edge>
    <edge id="I6H6" from="I6" to="H6" priority="1" type="local">
        <lane id="I6H6_0" index="0" speed="11.11" length="124.07" shape="1053.25,837.52 931.87,811.80"/>
    </edge>
    <edge id="I6I5" from="I6" to="I5" priority="1" type="local">
        <lane id="I6I5_0" index="0" speed="11.11" length="98.99" shape="1066.25,830.43 1077.23,732.05"/>
    </edge>
    <edge id="I6I7" from="I6" to="I7" priority="3" type="arterial">
        <lane id="I6I7_0" index="0" speed="16.67" length="124.08" shape="1060.48,849.90 1088.23,970.84"/>
        <lane id="I6I7_1" index="1" speed="16.67" length="124.08" shape="1063.60,849.19 1091.35,970.13"/>
    </edge>
    <edge id="I6J6" from="I6" to="J6" priority="1" type="local">
        <lane id="I6J6_0" index="0" speed="11.11" length="125.62" shape="1072.00,842.26 1197.25,832.64"/>
    </edge>
    <edge id="I7H7" from="I7" to="H7" priority="1" type="local">
        <lane id="I7H7_0" index="0" speed="11.11" length="162.06" shape="1083.72,977.45 921.70,973.99"/>
    </edge>
    <edge id="I7I6" from="I7" to="I6" priority="1" type="local">
        <lane id="I7I6_0" index="0" speed="11.11" length="124.08" shape="1094.47,969.41 1066.72,848.47"/>
    </edge>
    <edge id="I7I8" from="I7" to="I8" priority="3" type="arterial">
        <lane id="I7I8_0" index="0" speed="16.67" length="81.88" shape="1090.11,986.45 1088.06,1068.30"/>
        <lane id="I7I8_1" index="1" speed="16.67" length="81.88" shape="1093.31,986.53 1091.26,1068.38"/>
    </edge>
    <edge id="I7J7" from="I7" to="J7" priority="1" type="local">
        <lane id="I7J7_0" index="0" speed="11.11" length="101.30" shape="1105.46,981.28 1206.69,985.10"/>
    </edge>
    <edge id="I8H8" from="I8" to="H8" priority="3" type="arterial">
        <lane id="I8H8_0" index="0" speed="16.67" length="117.75" shape="1079.82,1074.52 964.32,1097.45"/>
        <lane id="I8H8_1" index="1" speed="16.67" length="117.75" shape="1080.44,1077.66 964.94,1100.59"/>
    </edge>
    <edge id="I8I7" from="I8" to="I7" priority="3" type="arterial">
        <lane id="I8I7_0" index="0" speed="16.67" length="81.88" shape="1097.66,1068.54 1099.71,986.69"/>
        <lane id="I8I7_1" index="1" speed="16.67" length="81.88" shape="1094.46,1068.46 1096.51,986.61"/>
    </edge>
    <edge id="I8J8" from="I8" to="J8" priority="3" type="arterial">
        <lane id="I8J8_0" index="0" speed="16.67" length="155.77" shape="1100.71,1083.47 1253.13,1115.59"/>
        <lane id="I8J8_1" index="1" speed="16.67" length="155.77" shape="1101.37,1080.34 1253.79,1112.46"/>
    </edge>
    <edge id="J0I0" from="J0" to="I0" priority="3" type="arterial">
        <lane id="J0I0_0" index="0" speed="16.67" length="100.83" shape="1206.24,39.21 1113.65,79.14"/>
        <lane id="J0I0_1" index="1" speed="16.67" length="100.83" shape="1207.50,42.15 1114.92,82.07"/>
    </edge>
    <edge id="J0J1" from="J0" to="J1" priority="1" type="local">
        <lane id="J0J1_0" index="0" speed="11.11" length="91.62" shape="1210.87,45.91 1248.15,129.60"/>
    </edge>
    <edge id="J1I1" from="J1" to="I1" priority="1" type="local">
        <lane id="J1I1_0" index="0" speed="11.11" length="151.83" shape="1239.78,138.57 1096.42,188.56"/>
    </edge>
    <edge id="J1J0" from="J1" to="J0" priority="3" type="arterial">
        <lane id="J1J0_0" index="0" speed="16.67" length="91.62" shape="1253.99,126.99 1216.71,43.31"/>
        <lane id="J1J0_1" index="1" speed="16.67" length="91.62" shape="1251.07,128.30 1213.79,44.61"/>
    </edge>
    <edge id="J1J2" from="J1" to="J2" priority="3" type="arterial">
        <lane id="J1J2_0" index="0" speed="16.67" length="158.74" shape="1246.05,146.00 1219.51,302.51"/>
        <lane id="J1J2_1" index="1" speed="16.67" length="158.74" shape="1249.20,146.53 1222.66,303.04"/>
    </edge>
    <edge id="J2I2" from="J2" to="I2" priority="3" type="arterial">
        <lane id="J2I2_0" index="0" speed="16.67" length="102.00" shape="1213.84,307.17 1111.87,304.55"/>
        <lane id="J2I2_1" index="1" speed="16.67" length="102.00" shape="1213.76,310.37 1111.79,307.75"/>
    </edge>
    <edge id="J2J1" from="J2" to="J1" priority="3" type="arterial">
        <lane id="J2J1_0" index="0" speed="16.67" length="158.74" shape="1228.97,304.11 1255.51,147.60"/>
        <lane id="J2J1_1" index="1" speed="16.67" length="158.74" shape="1225.82,303.58 1252.36,147.07"/>
    </edge>
    <edge id="J2J3" from="J2" to="J3" priority="1" type="local">
        <lane id="J2J3_0" index="0" speed="11.11" length="57.01" shape="1224.52,323.55 1241.14,378.08"/>
    </edge>
    <edge id="J3I3" from="J3" to="I3" priority="3" type="arterial">
        <lane id="J3I3_0" index="0" speed="16.67" length="156.41" shape="1235.24,387.77 1103.08,471.40"/>
        <lane id="J3I3_1" index="1" speed="16.67" length="156.41" shape="1236.96,390.47 1104.79,474.10"/>
    </edge>
    <edge id="J3J2" from="J3" to="J2" priority="1" type="local">
        <lane id="J3J2_0" index="0" speed="11.11" length="57.01" shape="1244.20,377.15 1227.58,322.62"/>
    </edge>
    <edge id="J3J4" from="J3" to="J4" priority="1" type="local">
        <lane id="J3J4_0" index="0" speed="11.11" length="153.13" shape="1244.94,396.18 1262.07,548.36"/>
    </edge>
    <edge id="J4I4" from="J4" to="I4" priority="3" type="arterial">
        <lane id="J4I4_0" index="0" speed="16.67" length="153.62" shape="1253.20,556.25 1104.88,596.24"/>
        <lane id="J4I4_1" index="1" speed="16.67" length="153.62" shape="1254.04,559.34 1105.72,599.33"/>
    </edge>
    <edge id="J4J3" from="J4" to="J3" priority="1" type="local">
        <lane id="J4J3_0" index="0" speed="11.11" length="153.13" shape="1265.25,548.00 1248.12,395.83"/>
    </edge>
    <edge id="J4J5" from="J4" to="J5" priority="1" type="local">
        <lane id="J4J5_0" index="0" speed="11.11" length="175.74" shape="1259.00,567.24 1188.04,728.01"/>
    </edge>
    <edge id="J5I5" from="J5" to="I5" priority="1" type="local">
        <lane id="J5I5_0" index="0" speed="11.11" length="95.04" shape="1181.98,731.50 1087.27,723.61"/>
    </edge>
    <edge id="J5J4" from="J5" to="J4" priority="1" type="local">
        <lane id="J5J4_0" index="0" speed="11.11" length="175.74" shape="1190.97,729.31 1261.93,568.53"/>
    </edge>
    <edge id="J5J6" from="J5" to="J6" priority="1" type="local">
        <lane id="J5J6_0" index="0" speed="11.11" length="82.20" shape="1186.76,739.26 1201.49,820.13"/>
    </edge>
    <edge id="J6I6" from="J6" to="I6" priority="3" type="arterial">
        <lane id="J6I6_0" index="0" speed="16.67" length="125.62" shape="1196.76,826.26 1071.51,835.88"/>
        <lane id="J6I6_1" index="1" speed="16.67" length="125.62" shape="1197.01,829.45 1071.76,839.07"/>
    </edge>
    <edge id="J6J5" from="J6" to="J5" priority="1" type="local">
        <lane id="J6J5_0" index="0" speed="11.11" length="82.20" shape="1204.64,819.56 1189.91,738.69"/>
    </edge>
    <edge id="J6J7" from="J6" to="J7" priority="1" type="local">
        <lane id="J6J7_0" index="0" speed="11.11" length="131.39" shape="1203.93,837.75 1213.61,968.78"/>
    </edge>
    <edge id="J7I7" from="J7" to="I7" priority="3" type="arterial">
        <lane id="J7I7_0" index="0" speed="16.67" length="101.30" shape="1206.93,978.70 1105.70,974.89"/>
        <lane id="J7I7_1" index="1" speed="16.67" length="101.30" shape="1206.81,981.90 1105.58,978.08"/>
    </edge>
    <edge id="J7J6" from="J7" to="J6" priority="1" type="local">
        <lane id="J7J6_0" index="0" speed="11.11" length="131.39" shape="1216.80,968.55 1207.12,837.51"/>
    </edge>
    <edge id="J7J8" from="J7" to="J8" priority="3" type="arterial">
        <lane id="J7J8_0" index="0" speed="16.67" length="122.89" shape="1213.59,989.98 1258.72,1104.28"/>
        <lane id="J7J8_1" index="1" speed="16.67" length="122.89" shape="1216.56,988.81 1261.69,1103.11"/>
    </edge>
    <edge id="J8I8" from="J8" to="I8" priority="1" type="local">
        <lane id="J8I8_0" index="0" speed="11.11" length="155.77" shape="1254.45,1109.33 1102.03,1077.21"/>
    </edge>
    <edge id="J8J7" from="J8" to="J7" priority="3" type="arterial">
        <lane id="J8J7_0" index="0" speed="16.67" length="122.89" shape="1267.64,1100.76 1222.52,986.45"/>
        <lane id="J8J7_1" index="1" speed="16.67" length="122.89" shape="1264.67,1101.93 1219.54,987.63"/>
    </edge>

    <junction id="A0" type="priority" x="56.12" y="63.20" incLanes="B0A0_0 B0A0_1 A1A0_0" intLanes=":A0_0_0 :A0_1_0 :A0_1_1" shape="61.50,56.48 62.23,69.26 60.27,69.75 59.56,70.27 59.02,70.97 58.66,71.84 58.47,72.90 52.09,72.33 52.74,67.62 53.75,63.73 55.13,60.67 56.88,58.45 59.01,57.05">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="44.68" y="191.58" incLanes="A0A1_0 B1A1_0 B1A1_1 A2A1_0" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_3_0 :A1_4_0 :A1_4_1 :A1_6_0 :A1_7_0" shape="42.53,179.67 48.90,180.23 49.14,182.35 49.62,183.01 50.33,183.41 51.28,183.53 52.46,183.39 54.45,192.78 51.58,194.20 50.80,195.39 50.46,196.89 50.55,198.70 51.08,200.83 41.96,203.83 40.62,198.88 40.20,195.13 40.43,191.95 41.07,188.73 41.85,184.84">
        <request index="0" response="00110000" foes="00110000" cont="0"/>
        <request index="1" response="00110000" foes="00110000" cont="0"/>
        <request index="2" response="11110000" foes="11110000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000111" cont="0"/>
        <request index="5" response="00000000" foes="10000111" cont="0"/>
        <request index="6" response="00000000" foes="00000100" cont="0"/>
        <request index="7" response="00111000" foes="00111100" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="77.47" y="291.53" incLanes="B2A2_0 A3A2_0 A3A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_6_0" shape="86.01,288.33 86.01,294.73 84.08,295.57 83.13,296.63 82.17,298.11 81.23,300.01 80.28,302.34 71.28,298.99 71.92,296.86 72.07,295.21 71.83,293.81 71.29,292.40 70.57,290.74 69.76,288.57 78.88,285.58 80.08,287.11 81.12,287.64 82.45,288.02 84.08,288.25">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="A3" type="priority" x="40.10" y="392.12" incLanes="A2A3_0 B3A3_0 A4A3_0 A4A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_8_0 :A3_3_0 :A3_4_0 :A3_5_0 :A3_6_0 :A3_6_1" shape="39.48,384.60 48.48,387.94 48.50,390.38 49.23,391.54 50.43,392.68 52.11,393.78 54.27,394.84 51.69,400.70 49.75,400.25 49.14,400.48 48.79,401.02 48.68,401.86 48.82,403.02 36.27,405.54 35.53,401.07 35.35,397.70 35.71,394.90 36.54,392.13 37.82,388.88">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A4" type="priority" x="69.33" y="537.55" incLanes="B4A4_0 B4A4_1 A5A4_0 A5A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_1_0 :A4_2_0 :A4_3_0 :A4_3_1 :A4_5_0 :A4_5_1 :A4_8_0" shape="83.83,533.72 81.51,546.30 79.42,546.33 78.77,546.74 78.38,547.40 78.26,548.32 78.40,549.49 65.88,552.15 61.41,530.64 73.96,528.12 75.41,530.48 76.82,531.48 78.70,532.35 81.03,533.09">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="A5" type="priority" x="104.87" y="705.15" incLanes="B5A5_0 A6A5_0 A4A5_0 A4A5_1" intLanes=":A5_0_0 :A5_1_0 :A5_2_0 :A5_3_0 :A5_4_0 :A5_4_1 :A5_7_0" shape="113.81,702.64 113.31,709.02 111.23,708.94 109.43,709.06 107.91,709.36 106.66,709.86 105.69,710.55 105.00,711.43 96.64,706.72 97.60,704.81 97.80,704.07 97.83,703.30 97.72,702.38 97.49,701.19 110.01,698.53 110.80,700.71 111.37,701.50 112.06,702.08 112.88,702.46">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="0000000" foes="1000000" cont="0"/>
        <request index="3" response="0000000" foes="1000010" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0001100" foes="0001110" cont="1"/>
    </junction>
    <junction id="A6" type="priority" x="55.21" y="793.28" incLanes="A5A6_0 A5A6_1 B6A6_0 B6A6_1 A7A6_0 A7A6_1" intLanes=":A6_0_0 :A6_0_1 :A6_9_0 :A6_3_0 :A6_4_0 :A6_4_1 :A6_6_0 :A6_6_1 :A6_8_0" shape="55.77,779.25 64.13,783.96 63.49,785.94 63.66,786.66 64.16,787.21 64.99,787.58 66.16,787.78 65.07,800.54 61.77,800.69 60.46,801.11 59.39,801.77 58.55,802.66 57.95,803.78 46.04,799.09 47.79,794.72 49.16,791.51 50.39,788.92 51.74,786.39 53.45,783.35">
        <request index="0" response="000000000" foes="000110000" cont="0"/>
        <request index="1" response="000000000" foes="000110000" cont="0"/>
        <request index="2" response="111000000" foes="111110000" cont="1"/>
        <request index="3" response="100000000" foes="100000000" cont="0"/>
        <request index="4" response="100000111" foes="100000111" cont="0"/>
        <request index="5" response="100000111" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A7" type="priority" x="0.00" y="933.30" incLanes="A6A7_0 A6A7_1 B7A7_0 B7A7_1 A8A7_0 A8A7_1" intLanes=":A7_0_0 :A7_8_0 :A7_2_0 :A7_2_1 :A7_4_0 :A7_5_0 :A7_6_0 :A7_6_1" shape="-1.59,919.88 10.32,924.57 10.36,926.78 11.14,927.68 12.43,928.45 14.23,929.08 16.53,929.58 14.95,939.05 13.00,939.05 12.54,939.39 12.42,939.95 12.64,940.73 13.20,941.73 5.18,947.00 1.96,941.64 -0.42,936.61 -1.97,931.92 -2.68,927.57 -2.55,923.55">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="11100000" foes="11110000" cont="1"/>
        <request index="2" response="11000000" foes="11000000" cont="0"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000011" foes="11000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00011110" cont="0"/>
        <request index="7" response="00000000" foes="00011110" cont="0"/>
    </junction>
    <junction id="A8" type="priority" x="96.18" y="1079.59" incLanes="B8A8_0 B8A8_1 A7A8_0" intLanes=":A8_0_0 :A8_0_1 :A8_2_0 :A8_2_1" shape="101.81,1072.59 103.10,1085.32 100.92,1085.25 98.74,1084.59 96.56,1083.34 94.39,1081.51 92.21,1079.09 90.04,1076.08 98.06,1070.81 99.07,1071.91 99.67,1072.27 100.32,1072.50 101.03,1072.61">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="153.82" y="57.64" incLanes="C0B0_0 C0B0_1 B1B0_0 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_8_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_6_0 :B0_6_1" shape="165.65,52.44 164.33,65.17 162.29,65.35 161.74,65.78 161.49,66.43 161.56,67.32 161.93,68.43 153.10,72.21 151.95,69.80 150.77,67.83 149.56,66.32 148.31,65.27 147.03,64.66 145.71,64.51 144.98,51.73 149.39,51.51 152.65,51.42 155.33,51.46 158.02,51.65 161.27,51.97">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="197.35" y="159.21" incLanes="C1B1_0 B2B1_0 B2B1_1 A1B1_0 B0B1_0 B0B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_13_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_14_0" shape="207.64,156.56 207.30,162.95 204.99,163.48 204.09,164.26 203.37,165.37 202.83,166.83 202.46,168.62 192.96,167.25 192.49,165.22 191.62,164.66 190.33,164.40 188.61,164.44 186.47,164.79 184.48,155.40 186.48,154.53 187.02,153.85 187.26,153.02 187.19,152.04 186.82,150.89 195.64,147.11 197.05,149.87 198.69,152.16 200.58,153.98 202.69,155.31 205.05,156.17">
        <request index="0"  response="0000000100000" foes="0001000100000" cont="0"/>
        <request index="1"  response="1110001100000" foes="1111001100000" cont="0"/>
        <request index="2"  response="1110001100000" foes="1111001100000" cont="0"/>
        <request index="3"  response="1100111100000" foes="1100111100000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000100000000" cont="0"/>
        <request index="5"  response="0000000000000" foes="1001100001111" cont="0"/>
        <request index="6"  response="0100000000000" foes="0101100001110" cont="1"/>
        <request index="7"  response="0100000000000" foes="0100000001000" cont="0"/>
        <request index="8"  response="1100001110000" foes="1100001111000" cont="0"/>
        <request index="9"  response="1100001100111" foes="1100001100111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000000000110" cont="0"/>
        <request index="11" response="0000000000000" foes="0001111001110" cont="0"/>
        <request index="12" response="0000000110000" foes="0001100111110" cont="1"/>
    </junction>
    <junction id="B2" type="priority" x="178.27" y="291.52" incLanes="B1B2_0 C2B2_0 C2B2_1 B3B2_0 B3B2_1 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_8_1 :B2_15_0 :B2_11_0 :B2_12_0 :B2_12_1 :B2_14_0" shape="176.56,280.94 186.06,282.31 186.52,284.64 187.38,285.57 188.66,286.36 190.36,286.99 192.47,287.46 190.31,300.08 188.21,300.14 187.55,300.55 187.15,301.22 187.02,302.15 187.15,303.32 174.60,305.83 173.81,302.43 172.92,299.66 171.94,297.50 170.85,295.95 169.67,295.03 168.38,294.72 168.38,288.32 170.59,288.12 172.45,287.50 173.99,286.47 175.18,285.04 176.04,283.19">
        <request index="0"  response="000010000100000" foes="000010000100000" cont="0"/>
        <request index="1"  response="111110001100000" foes="111110001100000" cont="0"/>
        <request index="2"  response="111110001100000" foes="111110001100000" cont="0"/>
        <request index="3"  response="111001101100000" foes="111001101100000" cont="0"/>
        <request index="4"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000000000000000" foes="100011100001111" cont="0"/>
        <request index="6"  response="000000000000000" foes="011011100001110" cont="0"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="000000001110000" foes="111000001111000" cont="0"/>
        <request index="9"  response="000000001110000" foes="111000001111000" cont="0"/>
        <request index="10" response="000000001100000" foes="111000001100111" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000110" cont="0"/>
        <request index="12" response="000011111000000" foes="000011111001110" cont="0"/>
        <request index="13" response="000011111000000" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100100000" foes="000011100101110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="213.50" y="468.25" incLanes="C3B3_0 B4B3_0 B4B3_1 A3B3_0 B2B3_0 B2B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_2_1 :B3_4_0 :B3_4_1 :B3_6_0 :B3_15_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_12_1 :B3_16_0" shape="222.82,461.91 225.74,471.06 222.33,472.16 219.79,473.08 217.79,474.05 215.97,475.32 213.99,477.12 211.50,479.69 202.19,470.89 203.10,469.01 202.86,468.10 202.15,467.22 200.98,466.36 199.35,465.53 201.92,459.67 203.87,460.13 204.47,459.90 204.83,459.36 204.94,458.51 204.80,457.36 217.36,454.85 217.97,457.35 218.70,459.32 219.55,460.76 220.52,461.67 221.61,462.06">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="111100011000000" foes="111110011000000" cont="0"/>
        <request index="2"  response="111001111000000" foes="111001111000000" cont="0"/>
        <request index="3"  response="111001111000000" foes="111001111000000" cont="0"/>
        <request index="4"  response="000000000000000" foes="100001000000000" cont="0"/>
        <request index="5"  response="000000000000000" foes="100001000000000" cont="0"/>
        <request index="6"  response="000000000000000" foes="100011000001110" cont="0"/>
        <request index="7"  response="011100000000000" foes="011111000001110" cont="1"/>
        <request index="8"  response="011000000000000" foes="011000000001100" cont="0"/>
        <request index="9"  response="111000011110000" foes="111000011111100" cont="0"/>
        <request index="10" response="111000011000010" foes="111000011000010" cont="0"/>
        <request index="11" response="000000000000000" foes="000000010000010" cont="0"/>
        <request index="12" response="000000000000000" foes="000011110001110" cont="0"/>
        <request index="13" response="000000000000000" foes="000011110001110" cont="0"/>
        <request index="14" response="000000001110000" foes="000011001111110" cont="1"/>
    </junction>
    <junction id="B4" type="priority" x="136.32" y="549.90" incLanes="B3B4_0 B3B4_1 C4B4_0 B5B4_0 B5B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_15_0 :B4_15_1 :B4_16_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_10_1 :B4_12_0 :B4_13_0 :B4_14_0" shape="141.64,534.96 150.94,543.75 149.86,545.37 149.88,545.93 150.27,546.33 151.04,546.57 152.19,546.64 152.21,553.04 149.87,553.16 148.04,553.47 146.72,554.00 145.92,554.73 145.63,555.66 145.86,556.80 133.92,561.42 132.22,558.08 131.23,556.83 130.15,555.88 128.97,555.21 127.71,554.82 130.03,542.23 133.11,541.75 134.95,540.79 136.98,539.33 139.21,537.39">
        <request index="0"  response="000000000000000" foes="000110001100000" cont="0"/>
        <request index="1"  response="111000000000000" foes="111110011100000" cont="1"/>
        <request index="2"  response="111000000000000" foes="111110011100000" cont="1"/>
        <request index="3"  response="110010000000000" foes="110011111100000" cont="1"/>
        <request index="4"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="5"  response="100000000001111" foes="100111000001111" cont="0"/>
        <request index="6"  response="100000000001111" foes="100111000001111" cont="0"/>
        <request index="7"  response="010000000001110" foes="010111000001110" cont="0"/>
        <request index="8"  response="010000000001000" foes="010000000001000" cont="0"/>
        <request index="9"  response="110000011101000" foes="110000011101000" cont="0"/>
        <request index="10" response="110000011100111" foes="110000011101111" cont="0"/>
        <request index="11" response="110000011100111" foes="110000011100111" cont="0"/>
        <request index="12" response="000000000000000" foes="000000000000110" cont="0"/>
        <request index="13" response="000000000000000" foes="000111110001110" cont="0"/>
        <request index="14" response="000000000000000" foes="000111001101110" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="199.31" y="712.57" incLanes="C5B5_0 C5B5_1 B6B5_0 A5B5_0 B4B5_0 B4B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_14_0 :B5_3_0 :B5_4_0 :B5_4_1 :B5_6_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0 :B5_11_1 :B5_13_0" shape="209.23,709.90 205.41,718.71 203.29,718.26 202.48,718.50 201.83,719.04 201.34,719.89 201.03,721.05 191.58,719.34 191.34,717.00 190.67,716.14 189.63,715.48 188.23,715.03 186.46,714.77 186.96,708.39 189.02,708.15 189.59,707.69 189.86,707.01 189.84,706.10 189.51,704.97 201.44,700.35 202.46,702.68 203.58,704.71 204.82,706.45 206.18,707.89 207.65,709.04">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000000000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100000000000" foes="11100101110000" cont="1"/>
        <request index="3"  response="10000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="10000000000111" foes="10001100000111" cont="0"/>
        <request index="5"  response="10000000000111" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000110" foes="11111100000110" cont="0"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111100" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000001000000" foes="00001101111110" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="182.72" y="804.09" incLanes="B5B6_0 B5B6_1 C6B6_0 B7B6_0 B7B6_1 A6B6_0 A6B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_15_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_7_0 :B6_8_0 :B6_9_0 :B6_16_0 :B6_11_0 :B6_12_0 :B6_12_1 :B6_14_0" shape="178.17,793.29 187.62,795.00 187.44,797.09 187.69,798.90 188.39,800.42 189.52,801.67 191.09,802.63 193.11,803.31 190.85,812.64 188.48,812.77 187.46,813.40 186.55,814.41 185.74,815.80 185.05,817.56 172.88,813.59 173.13,811.44 172.82,810.65 172.22,810.06 171.32,809.66 170.14,809.45 171.22,796.69 174.77,796.55 176.08,796.10 177.08,795.41 177.78,794.47">
        <request index="0"  response="000000000000000" foes="000000001100000" cont="0"/>
        <request index="1"  response="000000000000000" foes="111110011100000" cont="0"/>
        <request index="2"  response="000000000000000" foes="111110011100000" cont="0"/>
        <request index="3"  response="000001000000000" foes="111001011100000" cont="1"/>
        <request index="4"  response="000001000000000" foes="100001000000000" cont="0"/>
        <request index="5"  response="000011000001111" foes="100011000001111" cont="0"/>
        <request index="6"  response="000011000001111" foes="100011000001111" cont="0"/>
        <request index="7"  response="011011000001110" foes="011011000001110" cont="0"/>
        <request index="8"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="9"  response="000000000000000" foes="111000011111000" cont="0"/>
        <request index="10" response="000000000000110" foes="111000011100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011100001110" foes="000011110001110" cont="0"/>
        <request index="13" response="000011100001110" foes="000011110001110" cont="0"/>
        <request index="14" response="000011001111110" foes="000011001111110" cont="0"/>
    </junction>
    <junction id="B7" type="priority" x="133.20" y="955.60" incLanes="B6B7_0 B6B7_1 C7B7_0 C7B7_1 B8B7_0 B8B7_1 A7B7_0" intLanes=":B7_0_0 :B7_1_0 :B7_14_0 :B7_3_0 :B7_4_0 :B7_4_1 :B7_6_0 :B7_7_0 :B7_8_0 :B7_8_1 :B7_15_0 :B7_11_0 :B7_12_0 :B7_13_0" shape="131.16,941.23 143.33,945.21 143.08,947.31 143.40,948.04 144.00,948.55 144.90,948.84 146.09,948.92 146.29,958.52 142.84,959.04 141.68,959.62 140.90,960.41 140.49,961.41 140.45,962.63 130.91,963.73 129.79,960.61 128.70,959.41 127.25,958.43 125.45,957.69 123.30,957.19 124.88,947.72 127.33,947.29 128.42,946.43 129.43,945.13 130.34,943.40">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001110000" cont="0"/>
        <request index="2"  response="00001110000000" foes="11001111110000" cont="1"/>
        <request index="3"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="4"  response="00011100000111" foes="10011100000111" cont="0"/>
        <request index="5"  response="00011100000111" foes="10011100000111" cont="0"/>
        <request index="6"  response="01111100000110" foes="01111100000110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01000000000100" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001111100" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000001111100" cont="0"/>
        <request index="10" response="00000000000010" foes="11000001110010" cont="1"/>
        <request index="11" response="00000000000010" foes="00000001000010" cont="0"/>
        <request index="12" response="00011110000110" foes="00011111000110" cont="0"/>
        <request index="13" response="00011100110110" foes="00011100110110" cont="0"/>
    </junction>
    <junction id="B8" type="priority" x="146.87" y="1074.47" incLanes="C8B8_0 C8B8_1 A8B8_0 A8B8_1 B7B8_0" intLanes=":B8_0_0 :B8_1_0 :B8_1_1 :B8_3_0 :B8_3_1 :B8_8_0 :B8_6_0 :B8_7_0" shape="156.42,1066.48 158.42,1079.12 140.26,1081.57 138.97,1068.83 141.13,1068.14 141.84,1067.48 142.30,1066.61 142.51,1065.52 142.47,1064.23 152.01,1063.13 152.70,1065.27 153.34,1065.95 154.17,1066.38 155.20,1066.56">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="299.68" y="72.83" incLanes="D0C0_0 C1C0_0 C1C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_6_0 :C0_6_1" shape="307.44,65.54 311.61,74.19 309.12,75.76 308.32,76.62 307.81,77.53 307.59,78.48 307.67,79.49 295.16,82.19 294.39,80.22 293.81,79.50 293.10,78.96 292.25,78.59 291.27,78.39 292.60,65.66 295.79,66.14 298.24,66.68 300.28,67.09 302.26,67.17 304.53,66.72">
        <request index="0" response="00010000" foes="00010000" cont="0"/>
        <request index="1" response="00010000" foes="00010000" cont="0"/>
        <request index="2" response="11010000" foes="11010000" cont="0"/>
        <request index="3" response="00000000" foes="11000000" cont="0"/>
        <request index="4" response="00000000" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00011000" foes="00011100" cont="0"/>
        <request index="7" response="00011000" foes="00011100" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="319.78" y="165.75" incLanes="D1C1_0 D1C1_1 C2C1_0 B1C1_0 C0C1_0 C0C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_14_0 :C1_3_0 :C1_4_0 :C1_4_1 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_13_0" shape="328.99,159.81 328.51,169.39 324.78,169.88 323.30,170.65 322.08,171.78 321.11,173.25 320.40,175.08 311.18,172.40 311.34,170.24 310.97,169.46 310.32,168.88 309.36,168.51 308.12,168.33 308.46,161.94 310.58,161.62 311.24,161.12 311.63,160.39 311.76,159.43 311.61,158.24 324.12,155.54 325.05,157.82 325.78,158.64 326.68,159.24 327.75,159.63">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000000000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100000000000" foes="11100101110000" cont="1"/>
        <request index="3"  response="10000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="10000000000111" foes="10001100000111" cont="0"/>
        <request index="5"  response="10000000000111" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000110" foes="01111100000110" cont="0"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111100" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000000000" foes="00001100111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="278.21" y="308.66" incLanes="C1C2_0 C1C2_1 D2C2_0 C3C2_0 C3C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_14_0 :C2_3_0 :C2_4_0 :C2_4_1 :C2_6_0 :C2_7_0 :C2_8_0 :C2_15_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_13_0" shape="274.78,297.55 284.00,300.23 283.72,302.28 284.14,304.17 285.25,305.91 287.05,307.49 289.55,308.91 292.74,310.18 289.67,319.28 287.62,319.01 286.95,319.31 286.53,319.91 286.34,320.79 286.39,321.97 276.87,323.20 276.31,320.58 275.35,318.34 273.99,316.50 272.24,315.05 270.10,313.99 267.55,313.33 269.72,300.71 272.03,300.66 272.95,300.26 273.72,299.60 274.33,298.70">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11111001110000" cont="0"/>
        <request index="2"  response="00000100000000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000100000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111100000110" foes="01111100000110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11100001111100" cont="0"/>
        <request index="9"  response="00000000000010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000010" foes="00000001000010" cont="0"/>
        <request index="11" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="12" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="13" response="00001100111110" foes="00001100111110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="295.53" y="442.04" incLanes="D3C3_0 C4C3_0 C4C3_1 B3C3_0 B3C3_1 C2C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_7_0 :C3_8_0 :C3_14_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_13_0" shape="307.79,442.28 306.00,448.42 303.90,448.56 303.19,449.29 302.71,450.47 302.46,452.09 302.45,454.15 289.66,454.69 289.14,452.60 288.58,451.99 287.81,451.67 286.85,451.65 285.68,451.91 282.76,442.76 285.57,441.75 287.84,440.68 289.57,439.55 290.76,438.37 291.40,437.13 291.50,435.84 301.02,434.60 302.11,438.09 303.10,439.48 304.37,440.65 305.93,441.58">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11111001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="00000000000000" foes="01111100000110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="00000001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="00000001110000" foes="11100001110010" cont="1"/>
        <request index="10" response="00000001000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001111000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001111000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00001100111000" foes="00001100111110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="300.05" y="549.33" incLanes="D4C4_0 D4C4_1 C5C4_0 B4C4_0 C3C4_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_15_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_6_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_10_0 :C4_11_0 :C4_12_0 :C4_12_1 :C4_14_0" shape="310.14,545.05 307.31,557.54 304.61,557.38 303.62,557.72 302.88,558.34 302.38,559.25 302.12,560.43 292.57,559.44 292.68,557.34 292.52,555.62 292.10,554.28 291.42,553.33 290.48,552.75 289.28,552.57 289.26,546.17 291.60,545.55 292.39,544.80 292.94,543.74 293.23,542.38 293.28,540.71 306.07,540.17 306.60,542.49 307.17,543.39 307.95,544.12 308.94,544.67">
        <request index="0"  response="000000000000000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111100000000000" foes="111110001110000" cont="0"/>
        <request index="2"  response="111000000000000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="100000000000111" foes="100011100000111" cont="0"/>
        <request index="5"  response="100000000000111" foes="100011100000111" cont="0"/>
        <request index="6"  response="011100000000110" foes="011111100000110" cont="0"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111100" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111100" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="0"/>
        <request index="11" response="000000000000000" foes="000000001000010" cont="0"/>
        <request index="12" response="000000000000000" foes="000011111000110" cont="0"/>
        <request index="13" response="000000000000000" foes="000011111000110" cont="0"/>
        <request index="14" response="000000000000000" foes="000011100110110" cont="0"/>
    </junction>
    <junction id="C5" type="priority" x="279.53" y="747.41" incLanes="C4C5_0 C4C5_1 D5C5_0 C6C5_0 B5C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_13_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_11_0 :C5_12_0" shape="274.48,734.08 284.03,735.07 283.89,737.33 284.01,739.09 284.38,740.36 285.00,741.13 285.87,741.41 286.99,741.19 289.24,747.18 286.99,748.48 286.44,749.25 286.28,750.11 286.51,751.05 287.13,752.06 279.51,757.90 277.22,754.73 275.55,752.24 274.09,750.25 272.39,748.55 270.03,746.96 266.57,745.27 270.40,736.47 272.48,736.91 273.25,736.67 273.84,736.11 274.25,735.25">
        <request index="0"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111001100000" cont="0"/>
        <request index="2"  response="0000000000000" foes="1111001100000" cont="0"/>
        <request index="3"  response="0000110000000" foes="1100111100000" cont="1"/>
        <request index="4"  response="0000100000000" foes="1000100000000" cont="0"/>
        <request index="5"  response="0001100001110" foes="1001100001110" cont="0"/>
        <request index="6"  response="0101100001110" foes="0101100001110" cont="0"/>
        <request index="7"  response="0000000000000" foes="0100000001000" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100001111000" cont="0"/>
        <request index="9"  response="0000000000110" foes="1100001100110" cont="0"/>
        <request index="10" response="0000000000110" foes="0000000000110" cont="0"/>
        <request index="11" response="0001110001110" foes="0001111001110" cont="0"/>
        <request index="12" response="0001100111110" foes="0001100111110" cont="0"/>
    </junction>
    <junction id="C6" type="priority" x="354.85" y="845.69" incLanes="D6C6_0 D6C6_1 C7C6_0 C7C6_1 B6C6_0 B6C6_1 C5C6_0 C5C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_12_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_13_0 :C6_9_0 :C6_10_0 :C6_11_0" shape="361.43,836.26 364.91,845.21 362.71,847.10 361.83,848.74 361.09,850.84 360.49,853.40 360.04,856.42 350.51,855.31 349.07,852.69 347.04,851.41 344.14,850.14 340.36,848.89 335.71,847.65 337.97,838.32 339.86,838.49 340.28,838.23 340.34,837.74 340.06,837.03 339.42,836.08 347.04,830.24 349.35,832.90 351.69,834.89 354.07,836.22 356.48,836.90 358.94,836.91">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="C7" type="priority" x="342.57" y="951.14" incLanes="C6C7_0 D7C7_0 D7C7_1 C8C7_0 B7C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_1_1 :C7_3_0 :C7_4_0 :C7_5_0 :C7_5_1 :C7_15_0 :C7_8_0 :C7_9_0 :C7_9_1 :C7_11_0 :C7_12_0 :C7_13_0 :C7_16_0" shape="340.55,940.82 350.09,941.93 350.27,944.21 350.72,945.08 351.42,945.77 352.37,946.28 353.56,946.61 351.87,956.06 349.25,955.99 348.43,956.36 347.94,956.99 347.79,957.88 347.96,959.04 338.68,961.49 338.00,959.34 337.21,957.59 336.29,956.24 335.26,955.28 334.10,954.72 332.83,954.55 332.62,944.95 334.92,944.79 336.82,944.42 338.34,943.84 339.46,943.04 340.20,942.04">
        <request index="0"  response="000000001100000" foes="000000001100000" cont="0"/>
        <request index="1"  response="111000011100000" foes="111100011100000" cont="0"/>
        <request index="2"  response="111000011100000" foes="111100011100000" cont="0"/>
        <request index="3"  response="110011111100000" foes="110011111100000" cont="0"/>
        <request index="4"  response="000000000000000" foes="000011000000000" cont="0"/>
        <request index="5"  response="000000000000000" foes="100111000001111" cont="0"/>
        <request index="6"  response="000000000000000" foes="100111000001111" cont="0"/>
        <request index="7"  response="010000000000000" foes="010111000001110" cont="1"/>
        <request index="8"  response="010000000000000" foes="010000000001000" cont="0"/>
        <request index="9"  response="110000011110000" foes="110000011111000" cont="0"/>
        <request index="10" response="110000011110000" foes="110000011111000" cont="0"/>
        <request index="11" response="110000011100110" foes="110000011100110" cont="0"/>
        <request index="12" response="000000000000000" foes="000000000000110" cont="0"/>
        <request index="13" response="000000000000000" foes="000111110001110" cont="0"/>
        <request index="14" response="000000001100000" foes="000111001101110" cont="1"/>
    </junction>
    <junction id="C8" type="priority" x="365.92" y="1039.71" incLanes="D8C8_0 B8C8_0 B8C8_1 C7C8_0 C7C8_1" intLanes=":C8_0_0 :C8_1_0 :C8_1_1 :C8_3_0 :C8_3_1 :C8_5_0 :C8_6_0 :C8_7_0 :C8_7_1" shape="373.02,1040.33 367.98,1048.50 365.73,1047.29 363.92,1046.70 362.29,1046.60 360.60,1046.84 358.58,1047.28 355.98,1047.77 353.98,1035.13 356.06,1034.35 356.68,1033.69 357.04,1032.85 357.11,1031.83 356.91,1030.63 366.19,1028.18 366.90,1031.17 367.43,1033.52 368.05,1035.41 369.01,1037.05 370.58,1038.63">
        <request index="0" response="000100000" foes="000100000" cont="0"/>
        <request index="1" response="111100000" foes="111100000" cont="0"/>
        <request index="2" response="111100000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="110000000" cont="0"/>
        <request index="4" response="000000000" foes="110000000" cont="0"/>
        <request index="5" response="000000000" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000110" cont="0"/>
        <request index="7" response="000111000" foes="000111110" cont="0"/>
        <request index="8" response="000111000" foes="000111110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="450.79" y="-0.00" incLanes="E0D0_0 E0D0_1 D1D0_0 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_7_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_4_1 :D0_6_0" shape="460.02,-5.82 459.41,3.76 456.19,4.86 454.99,6.42 454.06,8.66 453.40,11.57 453.01,15.15 443.43,14.52 443.17,12.49 442.72,11.96 442.06,11.74 441.18,11.84 440.08,12.26 435.92,3.62 440.85,0.91 444.48,-1.51 447.50,-3.52 450.62,-4.99 454.56,-5.80">
        <request index="0" response="0000000" foes="0001000" cont="0"/>
        <request index="1" response="1110000" foes="1111000" cont="1"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000011" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="439.56" y="171.80" incLanes="D0D1_0 D0D1_1 E1D1_0 D2D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_14_0 :D1_3_0 :D1_4_0 :D1_4_1 :D1_6_0 :D1_7_0 :D1_8_0 :D1_15_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_13_0" shape="433.85,161.10 443.43,161.72 443.40,163.95 443.66,165.79 444.18,167.26 444.98,168.36 446.05,169.08 447.39,169.43 446.35,178.98 444.12,179.18 443.31,179.65 442.72,180.37 442.33,181.33 442.15,182.54 435.76,182.17 435.69,179.92 435.21,178.05 434.31,176.58 432.99,175.49 431.26,174.79 429.11,174.48 429.59,164.89 431.84,164.56 432.65,164.04 433.26,163.29 433.66,162.31">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11111001110000" cont="0"/>
        <request index="2"  response="00000100000000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000100000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111100000110" foes="01111100000110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11100001111100" cont="0"/>
        <request index="9"  response="00000000000010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000010" foes="00000001000010" cont="0"/>
        <request index="11" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="12" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="13" response="00001100111110" foes="00001100111110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="428.76" y="359.44" incLanes="D1D2_0 E2D2_0 E2D2_1 D3D2_0 D3D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_12_0 :D2_6_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_13_0" shape="426.21,347.98 432.60,348.35 433.08,350.47 433.80,351.12 434.83,351.49 436.18,351.60 437.84,351.43 439.43,360.89 437.33,361.99 436.68,363.03 436.30,364.39 436.18,366.09 436.33,368.11 426.81,369.33 425.71,366.85 424.59,365.74 423.09,364.70 421.21,363.75 418.95,362.88 422.02,353.79 424.17,353.71 424.96,352.98 425.57,351.78 425.98,350.11">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="D3" type="priority" x="444.99" y="485.56" incLanes="E3D3_0 E3D3_1 D4D3_0 D4D3_1 C3D3_0 D2D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_4_1 :D3_14_0 :D3_7_0 :D3_8_0 :D3_8_1 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0" shape="454.29,476.60 457.44,489.01 454.00,490.32 452.79,491.18 451.91,492.17 451.37,493.30 451.17,494.57 441.57,494.33 441.45,492.33 440.98,490.58 440.15,489.09 438.97,487.86 437.44,486.87 435.56,486.15 437.35,480.00 439.40,479.93 440.03,479.27 440.41,478.21 440.52,476.73 440.38,474.84 449.91,473.62 450.62,475.71 451.26,476.35 452.08,476.71 453.09,476.79">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001110000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11001111110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="4"  response="00000000000111" foes="10011100000111" cont="0"/>
        <request index="5"  response="00000000000111" foes="10011100000111" cont="0"/>
        <request index="6"  response="00000000000110" foes="01111100000110" cont="1"/>
        <request index="7"  response="00000000000100" foes="01000000000100" cont="0"/>
        <request index="8"  response="00000001111100" foes="11000001111100" cont="0"/>
        <request index="9"  response="00000001111100" foes="11000001111100" cont="0"/>
        <request index="10" response="00000001110010" foes="11000001110010" cont="0"/>
        <request index="11" response="00000001000010" foes="00000001000010" cont="0"/>
        <request index="12" response="00011111000110" foes="00011111000110" cont="0"/>
        <request index="13" response="00011100110110" foes="00011100110110" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="442.63" y="581.65" incLanes="D3D4_0 E4D4_0 E4D4_1 D5D4_0 D5D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_16_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_17_0" shape="439.71,570.17 449.31,570.41 449.69,572.58 450.23,573.29 450.99,573.75 451.97,573.96 453.18,573.93 454.72,586.63 451.32,587.50 450.10,588.23 449.21,589.14 448.63,590.24 448.38,591.54 435.61,590.67 435.32,588.36 434.83,587.46 434.11,586.73 433.16,586.18 431.97,585.80 434.80,573.31 437.48,573.45 438.43,573.07 439.12,572.40 439.55,571.43">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D5" type="priority" x="435.38" y="688.84" incLanes="D4D5_0 D4D5_1 E5D5_0 E5D5_1 D6D5_0 D6D5_1 C5D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_13_0 :D5_3_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_7_1 :D5_14_0 :D5_10_0 :D5_11_0 :D5_12_0" shape="429.73,677.61 442.50,678.47 442.79,680.69 443.29,681.47 444.03,682.02 445.01,682.36 446.23,682.47 446.20,692.07 443.61,692.73 442.68,693.57 441.98,694.74 441.51,696.24 441.28,698.08 431.70,697.55 431.33,695.52 430.77,694.97 429.95,694.73 428.87,694.81 427.54,695.20 425.29,689.21 427.45,687.30 428.27,685.61 428.93,683.43 429.41,680.76">
        <request index="0"  response="0000000000000" foes="0001000010000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111000110000" cont="0"/>
        <request index="2"  response="0000111000000" foes="1100111110000" cont="1"/>
        <request index="3"  response="0000110000000" foes="0000110000000" cont="0"/>
        <request index="4"  response="0001110000111" foes="1001110000111" cont="0"/>
        <request index="5"  response="0111110000110" foes="0111110000110" cont="0"/>
        <request index="6"  response="0000000000000" foes="0100000000100" cont="0"/>
        <request index="7"  response="0000000000000" foes="1100000111100" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100000111100" cont="0"/>
        <request index="9"  response="0000000000011" foes="1100000110011" cont="1"/>
        <request index="10" response="0000000000010" foes="0000000100010" cont="0"/>
        <request index="11" response="0001111000110" foes="0001111100110" cont="0"/>
        <request index="12" response="0001110010110" foes="0001110010110" cont="0"/>
    </junction>
    <junction id="D6" type="priority" x="428.34" y="817.11" incLanes="D5D6_0 E6D6_0 E6D6_1 D7D6_0 D7D6_1 C6D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_3_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_7_0 :D6_8_0 :D6_9_0 :D6_9_1 :D6_16_0 :D6_12_0 :D6_13_0 :D6_13_1 :D6_15_0" shape="425.67,807.37 435.26,807.90 435.97,810.43 436.98,811.49 438.43,812.42 440.32,813.22 442.63,813.88 439.72,826.34 437.61,826.28 436.92,826.65 436.48,827.30 436.28,828.21 436.32,829.40 423.62,830.98 423.20,828.52 422.64,826.59 421.92,825.19 421.05,824.33 420.04,824.01 418.87,824.23 415.39,815.28 418.47,813.97 421.00,812.66 422.99,811.35 424.43,810.03 425.32,808.70">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111100011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111100011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0000000000000000" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000011100000" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111110000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111110000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001100000" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D7" type="priority" x="447.35" y="969.89" incLanes="E7D7_0 D8D7_0 C7D7_0 D6D7_0 D6D7_1" intLanes=":D7_0_0 :D7_1_0 :D7_1_1 :D7_3_0 :D7_4_0 :D7_5_0 :D7_13_0 :D7_7_0 :D7_8_0 :D7_9_0 :D7_10_0 :D7_11_0 :D7_14_0" shape="457.64,970.41 455.34,976.38 453.36,976.02 452.74,976.29 452.37,976.85 452.25,977.71 452.38,978.87 446.10,980.11 445.37,977.78 444.14,975.76 442.42,974.06 440.20,972.66 437.50,971.58 434.30,970.81 435.99,961.36 438.12,961.31 438.82,960.89 439.27,960.22 439.47,959.28 439.43,958.09 452.13,956.51 452.72,960.33 453.43,963.55 454.28,966.17 455.26,968.19 456.38,969.60">
        <request index="0"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="1"  response="1110001100000" foes="1111001100000" cont="0"/>
        <request index="2"  response="1110001100000" foes="1111001100000" cont="0"/>
        <request index="3"  response="1100111100000" foes="1100111100000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000100000000" cont="0"/>
        <request index="5"  response="0000000000000" foes="1001100001110" cont="0"/>
        <request index="6"  response="0100000000000" foes="0101100001110" cont="1"/>
        <request index="7"  response="0100000000000" foes="0100000001000" cont="0"/>
        <request index="8"  response="1100001110000" foes="1100001111000" cont="0"/>
        <request index="9"  response="1100001100110" foes="1100001100110" cont="0"/>
        <request index="10" response="0000000000000" foes="0000000000110" cont="0"/>
        <request index="11" response="0000000000000" foes="0001111001110" cont="0"/>
        <request index="12" response="0000000110000" foes="0001100111110" cont="1"/>
    </junction>
    <junction id="D8" type="priority" x="474.32" y="1106.61" incLanes="E8D8_0 E8D8_1 C8D8_0 C8D8_1 D7D8_0" intLanes=":D8_0_0 :D8_1_0 :D8_2_0 :D8_6_0 :D8_4_0 :D8_5_0" shape="480.11,1098.79 482.17,1108.17 477.69,1109.17 474.20,1109.85 471.25,1110.04 468.41,1109.58 465.25,1108.32 461.32,1106.11 466.36,1097.94 468.16,1098.67 468.72,1098.53 469.04,1098.06 469.13,1097.25 468.99,1096.11 475.27,1094.87 476.22,1097.43 476.95,1098.24 477.84,1098.73 478.89,1098.92">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="E0" type="priority" x="620.23" y="10.86" incLanes="F0E0_0 F0E0_1 E1E0_0 E1E0_1 D0E0_0" intLanes=":E0_0_0 :E0_0_1 :E0_2_0 :E0_3_0 :E0_8_0 :E0_5_0 :E0_6_0 :E0_6_1" shape="635.95,13.46 628.97,24.18 627.06,23.41 626.36,23.54 625.82,24.02 625.45,24.83 625.24,25.99 612.50,24.79 612.71,21.38 612.63,18.57 612.28,16.36 611.65,14.76 610.74,13.77 609.55,13.38 610.16,3.80 616.04,4.30 620.39,5.03 623.88,6.14 627.19,7.81 630.99,10.20">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="00000000" foes="11010000" cont="0"/>
        <request index="3" response="00000000" foes="11000000" cont="0"/>
        <request index="4" response="00000111" foes="11000111" cont="1"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00011100" foes="00011100" cont="0"/>
        <request index="7" response="00011100" foes="00011100" cont="0"/>
    </junction>
    <junction id="E1" type="priority" x="603.50" y="189.63" incLanes="E0E1_0 E0E1_1 F1E1_0 E2E1_0 E2E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_15_0 :E1_4_0 :E1_5_0 :E1_6_0 :E1_7_0 :E1_8_0 :E1_8_1 :E1_16_0 :E1_11_0 :E1_12_0 :E1_12_1 :E1_14_0" shape="598.56,173.77 611.30,174.96 611.43,176.88 611.78,177.29 612.31,177.34 613.04,177.01 613.95,176.32 620.24,183.57 616.52,186.71 613.68,189.15 611.54,191.37 609.89,193.90 608.57,197.23 607.37,201.87 594.87,199.13 594.90,196.91 594.51,196.09 593.86,195.46 592.94,195.03 591.75,194.79 592.78,185.25 595.49,184.20 596.55,182.63 597.42,180.37 598.08,177.42">
        <request index="0"  response="000000000000000" foes="000010000100000" cont="0"/>
        <request index="1"  response="000000000000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="000000000000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="000001100000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001111" foes="100011100001111" cont="0"/>
        <request index="6"  response="000011100001110" foes="011011100001110" cont="0"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="000000000000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="000000000000000" foes="111000001111000" cont="0"/>
        <request index="10" response="000000000000111" foes="111000001100111" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011111001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011111001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="571.54" y="335.49" incLanes="E1E2_0 E1E2_1 F2E2_0 E3E2_0 D2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_14_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_15_0 :E2_11_0 :E2_12_0 :E2_13_0" shape="568.19,320.90 580.69,323.64 580.61,325.60 580.93,326.10 581.50,326.29 582.32,326.15 583.38,325.69 586.34,331.36 582.94,333.28 580.20,335.14 578.14,336.92 576.75,338.64 576.03,340.29 575.98,341.87 566.54,343.63 565.70,341.52 565.01,340.84 564.14,340.43 563.09,340.26 561.87,340.36 560.28,330.89 563.80,329.34 565.22,327.89 566.43,326.01 567.42,323.67">
        <request index="0"  response="00000000000000" foes="00000001100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110011100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110011100000" cont="0"/>
        <request index="3"  response="00001100000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="5"  response="00011000001111" foes="10011000001111" cont="0"/>
        <request index="6"  response="00011000001111" foes="10011000001111" cont="0"/>
        <request index="7"  response="01011000001110" foes="01011000001110" cont="0"/>
        <request index="8"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000011101000" cont="0"/>
        <request index="10" response="00000000000110" foes="11000011100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011110001110" cont="0"/>
        <request index="13" response="00011001101110" foes="00011001101110" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="592.49" y="448.18" incLanes="F3E3_0 F3E3_1 E4E3_0 E4E3_1 D3E3_0 D3E3_1 E2E3_0 E2E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_14_0 :E3_7_0 :E3_8_0 :E3_9_0 :E3_10_0 :E3_11_0 :E3_11_1 :E3_15_0" shape="602.49,441.28 602.96,450.87 600.77,451.97 600.02,453.26 599.51,455.02 599.24,457.28 599.20,460.02 586.40,460.35 585.91,458.24 585.36,457.60 584.59,457.23 583.61,457.14 582.42,457.33 579.28,444.93 582.43,443.67 583.46,442.83 584.13,441.86 584.43,440.74 584.37,439.49 593.80,437.74 595.09,439.88 596.34,440.59 597.99,441.06 600.04,441.29">
        <request index="0"  response="00000000100000" foes="00001000100000" cont="0"/>
        <request index="1"  response="11110001100000" foes="11111001100000" cont="0"/>
        <request index="2"  response="11110001100000" foes="11111001100000" cont="0"/>
        <request index="3"  response="11100101100000" foes="11100101100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100001111" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100001110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001111000" cont="0"/>
        <request index="9"  response="11100001100111" foes="11100001100111" cont="0"/>
        <request index="10" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111001110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111001110" cont="0"/>
        <request index="13" response="00000000110000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="E4" type="priority" x="595.46" y="563.15" incLanes="F4E4_0 E5E4_0 E5E4_1 D4E4_0 D4E4_1 E3E4_0 E3E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_16_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_11_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_17_0" shape="605.87,558.31 607.33,567.80 605.24,568.57 604.61,569.22 604.25,570.06 604.16,571.08 604.35,572.28 591.93,575.40 590.75,572.56 589.92,571.61 588.93,570.98 587.78,570.68 586.48,570.68 584.94,557.98 587.14,557.27 587.89,556.62 588.42,555.77 588.73,554.73 588.81,553.50 601.60,553.17 602.14,556.30 602.74,557.34 603.57,558.02 604.61,558.34">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E5" type="priority" x="627.13" y="689.40" incLanes="F5E5_0 E6E5_0 D5E5_0 E4E5_0 E4E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_3_0 :E5_4_0 :E5_5_0 :E5_14_0 :E5_7_0 :E5_8_0 :E5_9_0 :E5_10_0 :E5_11_0 :E5_11_1 :E5_15_0" shape="637.13,688.03 635.94,694.32 633.74,694.12 631.74,694.39 629.96,695.12 628.38,696.33 627.00,698.00 625.84,700.14 617.07,696.23 617.54,694.20 617.30,693.49 616.75,692.98 615.88,692.67 614.70,692.56 614.73,682.96 616.95,682.54 617.63,682.00 618.02,681.25 618.13,680.28 617.95,679.10 630.36,675.98 631.34,679.46 632.37,682.35 633.47,684.65 634.63,686.36 635.85,687.49">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="11110001100000" foes="11111001100000" cont="0"/>
        <request index="2"  response="11110001100000" foes="11111001100000" cont="0"/>
        <request index="3"  response="11100101100000" foes="11100101100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100001110" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100001110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001111000" cont="0"/>
        <request index="9"  response="11100001100110" foes="11100001100110" cont="0"/>
        <request index="10" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111001110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111001110" cont="0"/>
        <request index="13" response="00000000110000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="E6" type="priority" x="556.73" y="847.13" incLanes="E5E6_0 E5E6_1 F6E6_0 F6E6_1 E7E6_0 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_2_0 :E6_3_0 :E6_4_0 :E6_4_1 :E6_13_0 :E6_7_0 :E6_8_0 :E6_9_0 :E6_10_0 :E6_11_0 :E6_14_0" shape="556.60,831.72 565.37,835.63 564.90,837.58 565.13,838.18 565.66,838.54 566.51,838.66 567.67,838.53 569.46,847.96 566.71,848.67 564.51,849.64 562.88,850.88 561.80,852.37 561.29,854.13 561.34,856.15 555.01,857.11 553.77,854.71 552.51,853.67 550.84,852.75 548.75,851.94 546.23,851.25 549.15,838.78 551.70,838.40 552.96,837.47 554.19,836.05 555.40,834.13">
        <request index="0"  response="0000000110000" foes="0000000110000" cont="0"/>
        <request index="1"  response="1110001110000" foes="1111001110000" cont="0"/>
        <request index="2"  response="1100111110000" foes="1100111110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000100000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1001100000111" cont="0"/>
        <request index="5"  response="0000000000000" foes="1001100000111" cont="0"/>
        <request index="6"  response="0110000000000" foes="0111100000110" cont="1"/>
        <request index="7"  response="0100000000000" foes="0100000000100" cont="0"/>
        <request index="8"  response="1100001111000" foes="1100001111100" cont="0"/>
        <request index="9"  response="1100001110010" foes="1100001110010" cont="0"/>
        <request index="10" response="0000000000000" foes="0000001000010" cont="0"/>
        <request index="11" response="0000000000000" foes="0001111000110" cont="0"/>
        <request index="12" response="0000000111000" foes="0001100111110" cont="1"/>
    </junction>
    <junction id="E7" type="priority" x="583.27" y="1021.99" incLanes="F7E7_0 E8E7_0 D7E7_0 E6E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_2_0 :E7_3_0 :E7_12_0 :E7_13_0 :E7_6_0 :E7_7_0 :E7_8_0 :E7_9_0 :E7_10_0 :E7_11_0" shape="588.54,1013.03 592.79,1017.82 590.23,1020.07 588.34,1021.80 586.89,1023.33 585.66,1025.03 584.41,1027.23 582.92,1030.29 574.23,1026.22 574.75,1024.05 574.56,1023.15 574.07,1022.37 573.28,1021.71 572.19,1021.17 574.48,1015.19 577.07,1015.73 577.92,1015.49 578.45,1014.90 578.69,1013.97 578.62,1012.69 584.95,1011.73 585.62,1013.63 586.15,1014.03 586.81,1014.07 587.61,1013.73">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="1"/>
        <request index="5"  response="000000000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="010000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000000100110" foes="000110100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="E8" type="priority" x="551.63" y="1089.67" incLanes="E7E8_0 E7E8_1 F8E8_0 F8E8_1 D8E8_0" intLanes=":E8_0_0 :E8_0_1 :E8_2_0 :E8_3_0 :E8_4_0 :E8_4_1 :E8_6_0 :E8_7_0" shape="551.04,1075.82 559.73,1079.89 559.24,1081.92 559.46,1082.65 560.00,1083.18 560.86,1083.52 562.04,1083.67 561.66,1093.26 558.17,1093.11 555.57,1093.01 553.42,1093.02 551.29,1093.20 548.74,1093.62 545.32,1094.33 543.26,1084.95 545.86,1083.56 547.16,1082.24 548.46,1080.51 549.75,1078.38">
        <request index="0" response="00000000" foes="00110000" cont="0"/>
        <request index="1" response="00000000" foes="00110000" cont="0"/>
        <request index="2" response="00000000" foes="11110000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000111" foes="10000111" cont="0"/>
        <request index="5" response="00000111" foes="10000111" cont="0"/>
        <request index="6" response="00000100" foes="00000100" cont="0"/>
        <request index="7" response="00111100" foes="00111100" cont="0"/>
    </junction>
    <junction id="F0" type="priority" x="714.53" y="72.25" incLanes="G0F0_0 F1F0_0 F1F0_1 E0F0_0 E0F0_1" intLanes=":F0_0_0 :F0_0_1 :F0_2_0 :F0_3_0 :F0_4_0 :F0_5_0 :F0_6_0 :F0_6_1" shape="728.76,72.48 726.45,81.80 723.99,81.29 721.91,81.08 720.19,81.16 718.85,81.54 717.88,82.21 717.28,83.17 705.29,78.69 705.76,76.32 705.63,75.30 705.25,74.38 704.62,73.57 703.75,72.87 710.73,62.14 714.39,64.70 717.04,66.79 719.23,68.50 721.54,69.95 724.53,71.24">
        <request index="0" response="00010000" foes="00010000" cont="0"/>
        <request index="1" response="00010000" foes="00010000" cont="0"/>
        <request index="2" response="11010000" foes="11010000" cont="0"/>
        <request index="3" response="00000000" foes="11000000" cont="0"/>
        <request index="4" response="00000000" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00011000" foes="00011100" cont="0"/>
        <request index="7" response="00011000" foes="00011100" cont="0"/>
    </junction>
    <junction id="F1" type="priority" x="702.91" y="103.33" incLanes="F0F1_0 F0F1_1 G1F1_0 G1F1_1 F2F1_0 F2F1_1 E1F1_0 E1F1_1" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_15_0 :F1_4_0 :F1_5_0 :F1_6_0 :F1_7_0 :F1_8_0 :F1_8_1 :F1_16_0 :F1_11_0 :F1_12_0 :F1_13_0 :F1_13_1" shape="700.68,91.02 712.67,95.51 712.32,97.73 712.59,98.62 713.15,99.38 714.00,100.00 715.15,100.48 712.27,109.64 709.76,110.99 708.54,113.27 707.34,116.64 706.15,121.08 704.99,126.59 692.41,124.20 692.49,122.30 692.22,121.90 691.74,121.87 691.04,122.20 690.14,122.89 683.85,115.64 688.64,111.39 692.06,108.02 694.53,104.90 696.50,101.44 698.40,97.02">
        <request index="0"  response="000000000000000" foes="000010000100000" cont="0"/>
        <request index="1"  response="000000000000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="000000000000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="000001110000000" foes="111001111100000" cont="1"/>
        <request index="4"  response="110001100000000" foes="110001100000000" cont="0"/>
        <request index="5"  response="110011100001111" foes="110011100001111" cont="0"/>
        <request index="6"  response="001011100001110" foes="001011100001110" cont="0"/>
        <request index="7"  response="000000000000000" foes="001000000001000" cont="0"/>
        <request index="8"  response="000000000000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="000000000000000" foes="111000001111000" cont="0"/>
        <request index="10" response="000000000000111" foes="111000001100111" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011100001110" foes="000011100111110" cont="0"/>
        <request index="14" response="000011100001110" foes="000011100111110" cont="0"/>
    </junction>
    <junction id="F2" type="priority" x="668.26" y="284.93" incLanes="F1F2_0 F1F2_1 G2F2_0 F3F2_0 E2F2_0" intLanes=":F2_0_0 :F2_1_0 :F2_13_0 :F2_3_0 :F2_4_0 :F2_5_0 :F2_6_0 :F2_7_0 :F2_14_0 :F2_9_0 :F2_10_0 :F2_10_1 :F2_12_0" shape="663.25,277.06 675.82,279.46 675.83,281.76 676.22,282.66 676.87,283.40 677.78,283.98 678.94,284.40 676.53,293.69 674.27,293.53 673.52,293.87 673.04,294.50 672.80,295.40 672.83,296.58 666.47,297.32 666.09,295.12 665.51,293.47 664.73,292.35 663.75,291.77 662.58,291.73 661.21,292.23 658.24,286.56 660.37,284.68 661.27,283.26 662.04,281.51 662.70,279.45">
        <request index="0"  response="0000000000000" foes="0000100010000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111100110000" cont="0"/>
        <request index="2"  response="0000010000000" foes="1110010110000" cont="1"/>
        <request index="3"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="4"  response="0000110000111" foes="1000110000111" cont="0"/>
        <request index="5"  response="0111110000110" foes="0111110000110" cont="0"/>
        <request index="6"  response="0000000000000" foes="0110000000000" cont="0"/>
        <request index="7"  response="0000000000000" foes="1110000110100" cont="0"/>
        <request index="8"  response="0000000000011" foes="1110000110011" cont="1"/>
        <request index="9"  response="0000000000010" foes="0000000100010" cont="0"/>
        <request index="10" response="0000111000110" foes="0000111100110" cont="0"/>
        <request index="11" response="0000111000110" foes="0000111100110" cont="0"/>
        <request index="12" response="0000110010110" foes="0000110010110" cont="0"/>
    </junction>
    <junction id="F3" type="priority" x="686.60" y="443.56" incLanes="G3F3_0 G3F3_1 F4F3_0 F4F3_1 E3F3_0 F2F3_0" intLanes=":F3_0_0 :F3_1_0 :F3_1_1 :F3_3_0 :F3_4_0 :F3_5_0 :F3_14_0 :F3_7_0 :F3_8_0 :F3_8_1 :F3_10_0 :F3_11_0 :F3_12_0 :F3_13_0" shape="698.02,437.91 697.17,450.68 694.96,450.97 694.20,451.48 693.67,452.22 693.36,453.20 693.28,454.41 683.69,454.66 683.50,452.30 683.09,450.38 682.45,448.91 681.57,447.87 680.47,447.28 679.14,447.13 678.67,437.54 680.83,436.99 681.55,436.40 682.01,435.60 682.23,434.59 682.20,433.37 688.56,432.64 689.85,435.30 691.19,436.29 693.00,437.06 695.28,437.60">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="00000000000000" foes="11001111100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00000000001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="00000000001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000001000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001111000" foes="11000001111000" cont="0"/>
        <request index="9"  response="00000001111000" foes="11000001111000" cont="0"/>
        <request index="10" response="00000001100111" foes="11000001100111" cont="0"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011111001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="F4" type="priority" x="689.32" y="548.68" incLanes="G4F4_0 G4F4_1 F5F4_0 F5F4_1 E4F4_0 E4F4_1 F3F4_0" intLanes=":F4_0_0 :F4_1_0 :F4_13_0 :F4_3_0 :F4_4_0 :F4_4_1 :F4_6_0 :F4_7_0 :F4_8_0 :F4_14_0 :F4_10_0 :F4_11_0 :F4_12_0" shape="703.76,546.35 700.99,555.54 698.96,555.33 698.34,555.65 697.98,556.25 697.88,557.13 698.04,558.29 688.67,560.39 687.61,557.70 686.84,556.82 685.90,556.25 684.81,555.99 683.56,556.04 682.09,546.56 684.27,545.57 685.02,544.65 685.54,543.43 685.83,541.93 685.90,540.14 695.49,539.89 696.46,542.38 697.61,543.50 699.21,544.54 701.26,545.48">
        <request index="0"  response="0000000000000" foes="0000000110000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111001110000" cont="0"/>
        <request index="2"  response="0000110000000" foes="1100111110000" cont="1"/>
        <request index="3"  response="0000100000000" foes="1000100000000" cont="0"/>
        <request index="4"  response="0001100000111" foes="1001100000111" cont="0"/>
        <request index="5"  response="0001100000111" foes="1001100000111" cont="0"/>
        <request index="6"  response="0111100000110" foes="0111100000110" cont="0"/>
        <request index="7"  response="0000000000000" foes="0100000000100" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100001111100" cont="0"/>
        <request index="9"  response="0000000000010" foes="1100001110010" cont="1"/>
        <request index="10" response="0000000000010" foes="0000001000010" cont="0"/>
        <request index="11" response="0001110000110" foes="0001111000110" cont="0"/>
        <request index="12" response="0001100111110" foes="0001100111110" cont="0"/>
    </junction>
    <junction id="F5" type="priority" x="725.10" y="707.90" incLanes="G5F5_0 F6F5_0 F6F5_1 E5F5_0 F4F5_0" intLanes=":F5_0_0 :F5_1_0 :F5_2_0 :F5_3_0 :F5_4_0 :F5_4_1 :F5_13_0 :F5_7_0 :F5_8_0 :F5_9_0 :F5_10_0 :F5_11_0 :F5_14_0" shape="734.76,703.53 735.51,709.88 732.93,710.84 731.91,711.77 731.05,713.00 730.38,714.53 729.88,716.37 717.35,713.76 717.36,711.50 716.97,710.64 716.32,709.95 715.41,709.44 714.23,709.10 715.42,702.81 718.37,702.96 719.32,702.62 719.91,702.00 720.15,701.11 720.03,699.95 729.40,697.84 730.61,701.21 731.43,702.34 732.39,703.11 733.50,703.50">
        <request index="0"  response="0000000110000" foes="0000000110000" cont="0"/>
        <request index="1"  response="1110001110000" foes="1111001110000" cont="0"/>
        <request index="2"  response="1100101110000" foes="1100101110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000100000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1001100000111" cont="0"/>
        <request index="5"  response="0000000000000" foes="1001100000111" cont="0"/>
        <request index="6"  response="0110000000000" foes="0111100000110" cont="1"/>
        <request index="7"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="8"  response="1100001111000" foes="1100001111100" cont="0"/>
        <request index="9"  response="1100001110010" foes="1100001110010" cont="0"/>
        <request index="10" response="0000000000000" foes="0000001000010" cont="0"/>
        <request index="11" response="0000000000000" foes="0001101000110" cont="0"/>
        <request index="12" response="0000000111000" foes="0001100111110" cont="1"/>
    </junction>
    <junction id="F6" type="priority" x="701.91" y="819.50" incLanes="F5F6_0 F5F6_1 G6F6_0 G6F6_1 F7F6_0 F7F6_1 E6F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_1_1 :F6_15_0 :F6_4_0 :F6_5_0 :F6_5_1 :F6_7_0 :F6_8_0 :F6_9_0 :F6_9_1 :F6_16_0 :F6_12_0 :F6_13_0 :F6_14_0" shape="698.23,805.75 710.76,808.36 710.75,810.49 711.15,811.20 711.81,811.66 712.74,811.89 713.93,811.88 714.87,821.43 711.52,822.22 710.40,822.90 709.65,823.77 709.28,824.84 709.28,826.09 696.60,827.84 695.86,825.72 695.20,825.05 694.37,824.65 693.34,824.50 692.12,824.62 690.33,815.19 692.26,814.60 693.95,813.62 695.40,812.24 696.59,810.47 697.53,808.31">
        <request index="0"  response="000000000000000" foes="000000001100000" cont="0"/>
        <request index="1"  response="000000000000000" foes="111100011100000" cont="0"/>
        <request index="2"  response="000000000000000" foes="111100011100000" cont="0"/>
        <request index="3"  response="000011100000000" foes="110011111100000" cont="1"/>
        <request index="4"  response="000011000000000" foes="000011000000000" cont="0"/>
        <request index="5"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="6"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="7"  response="010111000001110" foes="010111000001110" cont="0"/>
        <request index="8"  response="000000000000000" foes="010000000001000" cont="0"/>
        <request index="9"  response="000000000000000" foes="110000011111000" cont="0"/>
        <request index="10" response="000000000000000" foes="110000011111000" cont="0"/>
        <request index="11" response="000000000000110" foes="110000011100110" cont="1"/>
        <request index="12" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="13" response="000111100001110" foes="000111110001110" cont="0"/>
        <request index="14" response="000111001101110" foes="000111001101110" cont="0"/>
    </junction>
    <junction id="F7" type="priority" x="713.82" y="906.10" incLanes="G7F7_0 F8F7_0 E7F7_0 F6F7_0 F6F7_1" intLanes=":F7_0_0 :F7_1_0 :F7_2_0 :F7_3_0 :F7_4_0 :F7_13_0 :F7_6_0 :F7_7_0 :F7_8_0 :F7_9_0 :F7_10_0 :F7_10_1 :F7_14_0" shape="723.86,906.84 721.38,912.74 718.37,912.96 717.12,914.29 716.05,916.44 715.14,919.39 714.40,923.16 704.92,921.69 704.93,919.79 704.63,919.39 704.14,919.35 703.44,919.69 702.54,920.39 698.29,915.60 701.10,912.98 703.36,910.57 705.08,908.37 706.25,906.39 706.87,904.62 706.94,903.08 719.62,901.33 720.34,903.71 720.96,904.69 721.75,905.54 722.72,906.26">
        <request index="0"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="1"  response="1111000110000" foes="1111100110000" cont="0"/>
        <request index="2"  response="1110010110000" foes="1110010110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000010000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000110000110" cont="0"/>
        <request index="5"  response="0111000000000" foes="0111110000110" cont="1"/>
        <request index="6"  response="0110000000000" foes="0110000000000" cont="0"/>
        <request index="7"  response="1110000111000" foes="1110000111100" cont="0"/>
        <request index="8"  response="1110000110010" foes="1110000110010" cont="0"/>
        <request index="9"  response="0000000000000" foes="0000000100010" cont="0"/>
        <request index="10" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="11" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000000011000" foes="0000110011110" cont="1"/>
    </junction>
    <junction id="F8" type="priority" x="684.46" y="1094.83" incLanes="F7F8_0 F7F8_1 G8F8_0 E8F8_0" intLanes=":F8_0_0 :F8_0_1 :F8_2_0 :F8_3_0 :F8_4_0 :F8_4_1 :F8_6_0 :F8_7_0" shape="679.63,1084.26 689.11,1085.74 689.01,1089.27 689.38,1090.55 690.01,1091.50 690.93,1092.13 692.11,1092.44 691.43,1098.80 674.64,1097.65 675.02,1088.06 677.30,1087.71 678.17,1087.19 678.84,1086.44 679.33,1085.46">
        <request index="0" response="00000000" foes="00110000" cont="0"/>
        <request index="1" response="00000000" foes="00110000" cont="0"/>
        <request index="2" response="00000000" foes="11110000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000111" foes="10000111" cont="0"/>
        <request index="5" response="00000111" foes="10000111" cont="0"/>
        <request index="6" response="00000100" foes="00000100" cont="0"/>
        <request index="7" response="00111100" foes="00111100" cont="0"/>
    </junction>
    <junction id="G0" type="priority" x="821.73" y="98.83" incLanes="H0G0_0 H0G0_1 G1G0_0 F0G0_0 F0G0_1" intLanes=":G0_0_0 :G0_7_0 :G0_2_0 :G0_3_0 :G0_4_0 :G0_5_0 :G0_5_1" shape="828.96,90.51 831.96,102.95 830.01,103.87 829.51,104.54 829.34,105.35 829.49,106.31 829.96,107.42 824.31,110.44 823.13,108.81 821.39,107.28 819.09,105.86 816.22,104.54 812.80,103.33 808.81,102.22 811.12,92.90 814.87,93.62 817.68,93.71 820.04,93.31 822.39,92.55 825.21,91.57">
        <request index="0" response="0000000" foes="0001000" cont="0"/>
        <request index="1" response="1110000" foes="1111000" cont="1"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="G1" type="priority" x="848.75" y="149.31" incLanes="H1G1_0 G2G1_0 F1G1_0 G0G1_0" intLanes=":G1_0_0 :G1_1_0 :G1_12_0 :G1_3_0 :G1_4_0 :G1_5_0 :G1_6_0 :G1_7_0 :G1_13_0 :G1_9_0 :G1_10_0 :G1_11_0" shape="856.56,147.38 854.97,156.84 852.71,156.92 851.87,157.34 851.21,158.02 850.75,158.95 850.47,160.14 844.13,159.26 844.13,156.80 843.41,154.56 841.98,152.54 839.82,150.74 836.95,149.17 833.36,147.81 836.25,138.66 838.16,138.93 838.64,138.68 838.80,138.16 838.65,137.38 838.17,136.33 843.82,133.31 846.12,137.34 848.35,140.70 850.51,143.38 852.60,145.39 854.61,146.72">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="110100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000110100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110010110" foes="000110010110" cont="0"/>
    </junction>
    <junction id="G2" type="priority" x="824.15" y="325.43" incLanes="G1G2_0 H2G2_0 H2G2_1 G3G2_0 F2G2_0 F2G2_1" intLanes=":G2_0_0 :G2_1_0 :G2_2_0 :G2_3_0 :G2_4_0 :G2_12_0 :G2_6_0 :G2_7_0 :G2_8_0 :G2_9_0 :G2_10_0 :G2_13_0" shape="822.46,314.43 828.79,315.32 828.93,317.55 829.38,318.35 830.08,318.95 831.03,319.34 832.23,319.53 831.62,329.11 829.15,329.69 828.26,330.54 827.61,331.78 827.18,333.39 826.98,335.39 820.59,335.15 820.05,332.77 819.31,331.79 818.26,330.96 816.88,330.27 815.19,329.72 817.61,320.42 819.87,320.20 820.75,319.43 821.48,318.21 822.05,316.54">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="G3" type="priority" x="819.44" y="452.41" incLanes="G2G3_0 H3G3_0 G4G3_0 F3G3_0 F3G3_1" intLanes=":G3_0_0 :G3_1_0 :G3_1_1 :G3_3_0 :G3_4_0 :G3_5_0 :G3_14_0 :G3_7_0 :G3_8_0 :G3_9_0 :G3_10_0 :G3_11_0 :G3_11_1 :G3_15_0" shape="816.63,441.80 823.03,442.04 823.33,445.47 823.83,446.58 824.55,447.29 825.51,447.60 826.70,447.51 828.79,456.88 826.43,457.86 825.71,458.59 825.30,459.48 825.20,460.52 825.41,461.73 816.18,464.35 814.81,461.07 813.93,459.89 812.93,459.03 811.79,458.47 810.52,458.23 811.37,445.46 814.23,445.20 815.24,444.71 815.98,443.98 816.44,443.01">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="11110001100000" foes="11111001100000" cont="0"/>
        <request index="2"  response="11110001100000" foes="11111001100000" cont="0"/>
        <request index="3"  response="11100101100000" foes="11100101100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100001110" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100001110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001111000" cont="0"/>
        <request index="9"  response="11100001100110" foes="11100001100110" cont="0"/>
        <request index="10" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111001110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111001110" cont="0"/>
        <request index="13" response="00000000110000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="G4" type="priority" x="861.50" y="600.54" incLanes="H4G4_0 H4G4_1 G5G4_0 F4G4_0 G3G4_0 G3G4_1" intLanes=":G4_0_0 :G4_1_0 :G4_1_1 :G4_14_0 :G4_4_0 :G4_5_0 :G4_6_0 :G4_7_0 :G4_8_0 :G4_8_1 :G4_10_0 :G4_11_0 :G4_12_0 :G4_13_0" shape="866.24,591.12 871.84,602.63 869.20,604.00 866.99,605.37 865.20,606.72 863.83,608.05 862.88,609.37 862.36,610.67 856.14,609.18 856.27,607.11 855.65,605.19 854.26,603.43 852.12,601.82 849.21,600.37 845.55,599.08 848.32,589.89 850.33,590.10 850.92,589.79 851.24,589.20 851.28,588.34 851.06,587.19 860.29,584.57 861.11,587.06 862.00,588.98 862.96,590.35 863.98,591.17 865.08,591.42">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11100000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11100000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11000000000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="10000000001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01000000001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="01000000001000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="0"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00011111001110" cont="0"/>
        <request index="13" response="00000000000000" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="G5" type="priority" x="839.00" y="694.34" incLanes="G4G5_0 H5G5_0 H5G5_1 G6G5_0 G6G5_1 F5G5_0" intLanes=":G5_0_0 :G5_1_0 :G5_2_0 :G5_3_0 :G5_4_0 :G5_5_0 :G5_6_0 :G5_7_0 :G5_13_0 :G5_9_0 :G5_10_0 :G5_10_1 :G5_12_0" shape="838.36,683.30 844.58,684.79 845.27,687.17 846.59,688.21 848.58,689.13 851.21,689.95 854.50,690.67 852.20,703.26 850.15,703.28 849.55,703.67 849.24,704.32 849.21,705.21 849.46,706.36 840.30,709.22 839.10,705.75 837.88,702.95 836.64,700.80 835.37,699.31 834.08,698.48 832.77,698.30 832.01,691.95 834.67,690.76 835.80,689.53 836.79,687.87 837.64,685.80">
        <request index="0"  response="0000100010000" foes="0000100010000" cont="0"/>
        <request index="1"  response="1111100110000" foes="1111100110000" cont="0"/>
        <request index="2"  response="1110010110000" foes="1110010110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000010000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000110000111" cont="0"/>
        <request index="5"  response="0000000000000" foes="0111110000110" cont="0"/>
        <request index="6"  response="0000000000000" foes="0110000000000" cont="0"/>
        <request index="7"  response="0000000111000" foes="1110000111100" cont="0"/>
        <request index="8"  response="0000000110000" foes="1110000110011" cont="1"/>
        <request index="9"  response="0000000100000" foes="0000000100010" cont="0"/>
        <request index="10" response="0000111100000" foes="0000111100110" cont="0"/>
        <request index="11" response="0000111100000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000110011000" foes="0000110011110" cont="0"/>
    </junction>
    <junction id="G6" type="priority" x="872.83" y="802.58" incLanes="H6G6_0 H6G6_1 G7G6_0 G7G6_1 F6G6_0 G5G6_0" intLanes=":G6_0_0 :G6_1_0 :G6_1_1 :G6_3_0 :G6_4_0 :G6_14_0 :G6_14_1 :G6_15_0 :G6_8_0 :G6_9_0 :G6_10_0 :G6_11_0 :G6_12_0 :G6_13_0" shape="883.52,797.99 881.82,807.44 879.20,807.89 877.89,808.81 876.58,810.18 875.27,812.02 873.96,814.31 865.44,809.90 866.02,807.97 865.82,807.33 865.30,806.92 864.46,806.72 863.29,806.74 862.35,797.19 865.15,796.47 866.01,795.84 866.51,795.02 866.65,794.03 866.43,792.85 875.60,789.98 876.42,792.14 877.45,793.98 878.67,795.48 880.09,796.65 881.70,797.48">
        <request index="0"  response="00000000000000" foes="00000001100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110011100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110011100000" cont="0"/>
        <request index="3"  response="00000000000000" foes="11001111100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001000000000" cont="0"/>
        <request index="5"  response="00000000001111" foes="10011000001111" cont="1"/>
        <request index="6"  response="00000000001111" foes="10011000001111" cont="1"/>
        <request index="7"  response="00000000001110" foes="01011000001110" cont="1"/>
        <request index="8"  response="00000000001000" foes="01000000001000" cont="0"/>
        <request index="9"  response="00000011111000" foes="11000011111000" cont="0"/>
        <request index="10" response="00000011100110" foes="11000011100110" cont="0"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011110001110" cont="0"/>
        <request index="13" response="00011001111110" foes="00011001111110" cont="0"/>
    </junction>
    <junction id="G7" type="priority" x="800.37" y="942.44" incLanes="G6G7_0 H7G7_0 H7G7_1 G8G7_0 G8G7_1 F7G7_0" intLanes=":G7_0_0 :G7_1_0 :G7_2_0 :G7_3_0 :G7_4_0 :G7_5_0 :G7_6_0 :G7_7_0 :G7_7_1 :G7_14_0 :G7_10_0 :G7_11_0 :G7_11_1 :G7_13_0" shape="802.94,930.51 811.47,934.93 810.97,937.06 811.27,937.94 811.94,938.70 812.97,939.35 814.37,939.87 810.78,952.15 808.65,951.97 807.92,952.31 807.40,952.93 807.10,953.84 807.01,955.03 797.42,955.22 797.23,951.91 796.80,949.10 796.14,946.77 795.24,944.93 794.10,943.57 792.72,942.70 795.20,936.80 797.70,936.79 798.98,936.00 800.28,934.69 801.60,932.86">
        <request index="0"  response="00001000010000" foes="00001000010000" cont="0"/>
        <request index="1"  response="11111000110000" foes="11111000110000" cont="0"/>
        <request index="2"  response="11100110110000" foes="11100110110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="00000110000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001110000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="01111110000110" cont="0"/>
        <request index="6"  response="00000000000000" foes="01100000000000" cont="0"/>
        <request index="7"  response="00000000111000" foes="11100000111100" cont="0"/>
        <request index="8"  response="00000000111000" foes="11100000111100" cont="0"/>
        <request index="9"  response="00000000110000" foes="11100000110011" cont="1"/>
        <request index="10" response="00000000100000" foes="00000000100010" cont="0"/>
        <request index="11" response="00001111100000" foes="00001111100110" cont="0"/>
        <request index="12" response="00001111100000" foes="00001111100110" cont="0"/>
        <request index="13" response="00001110010000" foes="00001110010110" cont="0"/>
    </junction>
    <junction id="G8" type="priority" x="803.57" y="1107.71" incLanes="H8G8_0 H8G8_1 F8G8_0 G7G8_0" intLanes=":G8_0_0 :G8_0_1 :G8_2_0 :G8_3_0 :G8_7_0 :G8_5_0 :G8_6_0" shape="813.84,1101.02 814.11,1110.62 810.17,1110.74 807.26,1110.81 804.85,1110.81 802.46,1110.71 799.55,1110.47 795.64,1110.07 796.32,1103.71 798.52,1103.19 799.27,1102.33 799.80,1101.06 800.10,1099.39 800.17,1097.32 809.77,1097.13 810.25,1099.34 810.82,1100.11 811.61,1100.64 812.62,1100.94">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="0000000" foes="1110000" cont="0"/>
        <request index="3" response="0000000" foes="1000000" cont="0"/>
        <request index="4" response="0000111" foes="1000111" cont="1"/>
        <request index="5" response="0000100" foes="0000100" cont="0"/>
        <request index="6" response="0011100" foes="0011100" cont="0"/>
    </junction>
    <junction id="H0" type="priority" x="989.67" y="58.46" incLanes="I0H0_0 H1H0_0 H1H0_1 G0H0_0 G0H0_1" intLanes=":H0_0_0 :H0_0_1 :H0_2_0 :H0_3_0 :H0_3_1 :H0_5_0 :H0_6_0 :H0_7_0 :H0_7_1" shape="999.92,57.50 997.80,66.86 995.29,67.40 994.10,68.52 992.95,70.20 991.85,72.44 990.79,75.25 978.65,71.18 978.93,69.17 978.63,68.57 978.06,68.22 977.19,68.14 976.04,68.32 973.04,55.87 978.67,54.70 982.91,54.24 986.47,54.39 990.02,55.06 994.28,56.13">
        <request index="0" response="000100000" foes="000100000" cont="0"/>
        <request index="1" response="000100000" foes="000100000" cont="0"/>
        <request index="2" response="110100000" foes="110100000" cont="0"/>
        <request index="3" response="000000000" foes="110000000" cont="0"/>
        <request index="4" response="000000000" foes="110000000" cont="0"/>
        <request index="5" response="000000000" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000111000" foes="000111100" cont="0"/>
        <request index="8" response="000111000" foes="000111100" cont="0"/>
    </junction>
    <junction id="H1" type="priority" x="953.30" y="166.87" incLanes="H0H1_0 H0H1_1 I1H1_0 I1H1_1 H2H1_0 G1H1_0 G1H1_1" intLanes=":H1_0_0 :H1_1_0 :H1_1_1 :H1_3_0 :H1_4_0 :H1_5_0 :H1_14_0 :H1_7_0 :H1_8_0 :H1_8_1 :H1_10_0 :H1_11_0 :H1_12_0 :H1_15_0" shape="950.82,154.13 962.96,158.20 962.69,160.39 962.99,161.24 963.57,161.91 964.45,162.42 965.61,162.76 963.76,172.18 960.28,171.92 959.14,172.22 958.40,172.81 958.05,173.69 958.11,174.85 948.68,176.68 947.62,174.22 946.70,173.27 945.53,172.51 944.10,171.93 942.41,171.53 944.00,162.06 946.51,161.48 947.67,160.41 948.78,158.83 949.83,156.74">
        <request index="0"  response="00000000100000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11001111100000" foes="11001111100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00000000000000" foes="10011100001111" cont="0"/>
        <request index="6"  response="01000000000000" foes="01011100001110" cont="1"/>
        <request index="7"  response="01000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="0"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00011111001110" cont="0"/>
        <request index="13" response="00000000100000" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="H2" type="priority" x="986.02" y="335.75" incLanes="I2H2_0 I2H2_1 H3H2_0 G2H2_0 H1H2_0 H1H2_1" intLanes=":H2_0_0 :H2_1_0 :H2_1_1 :H2_13_0 :H2_4_0 :H2_5_0 :H2_6_0 :H2_7_0 :H2_8_0 :H2_9_0 :H2_10_0 :H2_11_0 :H2_12_0" shape="991.83,327.89 993.93,337.26 990.73,338.59 989.44,339.64 988.34,340.96 987.44,342.54 986.74,344.37 980.62,342.51 980.35,340.33 979.44,339.51 978.00,338.88 976.04,338.43 973.56,338.16 974.17,328.58 976.30,328.29 976.97,327.79 977.38,327.06 977.52,326.10 977.40,324.91 986.83,323.08 987.87,326.14 988.63,327.13 989.54,327.75 990.61,328.00">
        <request index="0"  response="0000000000000" foes="0001000100000" cont="0"/>
        <request index="1"  response="1110000000000" foes="1111001100000" cont="0"/>
        <request index="2"  response="1110000000000" foes="1111001100000" cont="0"/>
        <request index="3"  response="1100000000000" foes="1100111100000" cont="1"/>
        <request index="4"  response="1000000000000" foes="1000100000000" cont="0"/>
        <request index="5"  response="1000000001111" foes="1001100001111" cont="0"/>
        <request index="6"  response="0100000001110" foes="0101100001110" cont="0"/>
        <request index="7"  response="0100000001000" foes="0100000001000" cont="0"/>
        <request index="8"  response="1100001111000" foes="1100001111000" cont="0"/>
        <request index="9"  response="1100001100111" foes="1100001100111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000000000110" cont="0"/>
        <request index="11" response="0000000000000" foes="0001111001110" cont="0"/>
        <request index="12" response="0000000000000" foes="0001100111110" cont="0"/>
    </junction>
    <junction id="H3" type="priority" x="960.12" y="420.96" incLanes="H2H3_0 I3H3_0 I3H3_1 H4H3_0 G3H3_0 G3H3_1" intLanes=":H3_0_0 :H3_1_0 :H3_2_0 :H3_3_0 :H3_4_0 :H3_13_0 :H3_6_0 :H3_7_0 :H3_8_0 :H3_9_0 :H3_10_0 :H3_10_1 :H3_14_0" shape="959.98,410.43 966.10,412.29 966.50,414.89 967.58,416.22 969.24,417.58 971.49,418.97 974.33,420.37 969.05,432.03 967.11,431.55 966.52,431.77 966.18,432.30 966.08,433.14 966.24,434.29 959.98,435.63 959.37,433.30 958.63,431.44 957.77,430.06 956.78,429.16 955.67,428.74 954.43,428.79 952.33,419.42 955.52,417.90 956.88,416.58 958.07,414.90 959.10,412.85">
        <request index="0"  response="0000000010000" foes="0000100010000" cont="0"/>
        <request index="1"  response="1111000110000" foes="1111100110000" cont="0"/>
        <request index="2"  response="1110010110000" foes="1110010110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000010000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000110000111" cont="0"/>
        <request index="5"  response="0111000000000" foes="0111110000110" cont="1"/>
        <request index="6"  response="0110000000000" foes="0110000000000" cont="0"/>
        <request index="7"  response="1110000111000" foes="1110000111100" cont="0"/>
        <request index="8"  response="1110000110011" foes="1110000110011" cont="0"/>
        <request index="9"  response="0000000000000" foes="0000000100010" cont="0"/>
        <request index="10" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="11" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000000011000" foes="0000110011110" cont="1"/>
    </junction>
    <junction id="H4" type="priority" x="985.56" y="540.19" incLanes="I4H4_0 H5H4_0 H5H4_1 G4H4_0 G4H4_1 H3H4_0" intLanes=":H4_0_0 :H4_1_0 :H4_2_0 :H4_3_0 :H4_4_0 :H4_5_0 :H4_6_0 :H4_7_0 :H4_7_1 :H4_14_0 :H4_10_0 :H4_11_0 :H4_11_1 :H4_13_0" shape="999.63,544.50 994.89,552.85 992.93,552.25 992.23,552.48 991.70,553.08 991.35,554.04 991.18,555.35 978.40,554.68 978.11,552.66 977.65,552.13 976.98,551.91 976.10,552.02 975.01,552.44 969.41,540.93 973.00,539.07 975.88,537.30 978.06,535.64 979.54,534.08 980.31,532.63 980.39,531.27 986.64,529.94 987.49,532.61 988.86,535.19 990.76,537.67 993.19,540.04 996.15,542.32">
        <request index="0"  response="00001000010000" foes="00001000010000" cont="0"/>
        <request index="1"  response="11101000110000" foes="11101000110000" cont="0"/>
        <request index="2"  response="11100110110000" foes="11100110110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="00000110000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001110000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="01101110000110" cont="0"/>
        <request index="6"  response="00000000000000" foes="01100000000000" cont="0"/>
        <request index="7"  response="00000000111000" foes="11100000111100" cont="0"/>
        <request index="8"  response="00000000111000" foes="11100000111100" cont="0"/>
        <request index="9"  response="00000000110000" foes="11100000110011" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001111100000" foes="00001111100110" cont="0"/>
        <request index="12" response="00001111100000" foes="00001111100110" cont="0"/>
        <request index="13" response="00001110010000" foes="00001110010110" cont="0"/>
    </junction>
    <junction id="H5" type="priority" x="976.25" y="719.41" incLanes="H4H5_0 H4H5_1 I5H5_0 H6H5_0 G5H5_0 G5H5_1" intLanes=":H5_0_0 :H5_1_0 :H5_14_0 :H5_3_0 :H5_4_0 :H5_4_1 :H5_6_0 :H5_7_0 :H5_8_0 :H5_8_1 :H5_10_0 :H5_11_0 :H5_12_0 :H5_13_0" shape="970.44,707.81 983.23,708.48 983.21,710.94 983.44,712.97 983.91,714.56 984.63,715.72 985.59,716.44 986.80,716.72 986.49,723.12 983.77,723.23 981.25,723.85 978.92,724.97 976.78,726.59 974.84,728.71 973.09,731.34 967.54,728.16 968.03,726.12 967.65,725.30 966.85,724.63 965.64,724.08 964.00,723.68 966.30,711.09 968.51,711.04 969.30,710.63 969.89,709.95 970.27,709.01">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100000000000" foes="11110001110000" cont="0"/>
        <request index="2"  response="11000000000000" foes="11001111110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="4"  response="10000000000111" foes="10011100000111" cont="0"/>
        <request index="5"  response="10000000000111" foes="10011100000111" cont="0"/>
        <request index="6"  response="01100000000110" foes="01111100000110" cont="0"/>
        <request index="7"  response="01000000000100" foes="01000000000100" cont="0"/>
        <request index="8"  response="11000001111100" foes="11000001111100" cont="0"/>
        <request index="9"  response="11000001111100" foes="11000001111100" cont="0"/>
        <request index="10" response="11000001110010" foes="11000001110010" cont="0"/>
        <request index="11" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="12" response="00000000000000" foes="00011111000110" cont="0"/>
        <request index="13" response="00000000000000" foes="00011100110110" cont="0"/>
    </junction>
    <junction id="H6" type="priority" x="923.33" y="811.63" incLanes="H5H6_0 I6H6_0 H7H6_0 G6H6_0" intLanes=":H6_0_0 :H6_1_0 :H6_2_0 :H6_3_0 :H6_4_0 :H6_12_0 :H6_6_0 :H6_7_0 :H6_8_0 :H6_9_0 :H6_10_0 :H6_13_0" shape="925.36,801.67 930.91,804.85 929.89,807.48 929.93,808.48 930.32,809.27 931.08,809.86 932.21,810.24 930.88,816.50 928.30,816.40 927.38,816.77 926.69,817.41 926.24,818.33 926.04,819.52 919.65,819.12 919.38,816.35 918.90,815.31 918.17,814.50 917.21,813.92 916.02,813.57 917.71,804.12 921.08,804.30 922.45,804.01 923.62,803.48 924.59,802.70">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000110" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110010" foes="110000110010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H7" type="priority" x="913.01" y="975.41" incLanes="H6H7_0 I7H7_0 H8H7_0 G7H7_0 G7H7_1" intLanes=":H7_0_0 :H7_1_0 :H7_2_0 :H7_3_0 :H7_4_0 :H7_12_0 :H7_6_0 :H7_7_0 :H7_8_0 :H7_9_0 :H7_10_0 :H7_13_0" shape="910.53,963.95 916.91,964.35 916.91,966.78 917.23,968.77 917.87,970.33 918.83,971.45 920.12,972.14 921.73,972.40 921.60,978.79 919.56,979.26 919.02,979.89 918.79,980.78 918.87,981.93 919.27,983.35 913.25,985.51 911.49,983.13 909.97,982.03 908.02,980.99 905.64,980.02 902.84,979.10 906.44,966.82 908.60,967.00 909.38,966.66 909.96,966.04 910.34,965.14">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000110" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110010" foes="110000110110" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="H8" type="priority" x="959.10" y="1103.38" incLanes="I8H8_0 I8H8_1 G8H8_0 H7H8_0" intLanes=":H8_0_0 :H8_1_0 :H8_1_1 :H8_3_0 :H8_7_0 :H8_5_0 :H8_6_0" shape="964.00,1095.88 965.87,1105.30 962.48,1105.95 959.95,1106.35 957.85,1106.58 955.74,1106.69 953.18,1106.76 949.72,1106.84 949.45,1097.25 951.52,1096.77 952.11,1096.22 952.40,1095.47 952.40,1094.52 952.09,1093.37 958.12,1091.20 959.64,1094.15 960.57,1095.10 961.61,1095.71 962.75,1095.97">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="1110000" cont="0"/>
        <request index="2" response="0000000" foes="1110000" cont="0"/>
        <request index="3" response="0000000" foes="1000000" cont="0"/>
        <request index="4" response="0000111" foes="1000111" cont="1"/>
        <request index="5" response="0000110" foes="0000110" cont="0"/>
        <request index="6" response="0011110" foes="0011110" cont="0"/>
    </junction>
    <junction id="I0" type="priority" x="1110.41" y="85.76" incLanes="J0I0_0 J0I0_1 I1I0_0 H0I0_0 H0I0_1" intLanes=":I0_0_0 :I0_7_0 :I0_2_0 :I0_3_0 :I0_4_0 :I0_4_1 :I0_6_0" shape="1113.02,77.67 1116.82,86.48 1114.61,88.28 1113.66,89.75 1112.82,91.60 1112.07,93.83 1111.43,96.44 1102.04,94.47 1102.04,92.22 1101.64,91.35 1100.98,90.64 1100.04,90.09 1098.84,89.71 1100.96,80.34 1103.55,80.79 1105.50,80.80 1107.12,80.43 1108.71,79.75 1110.57,78.81">
        <request index="0" response="0000000" foes="0001000" cont="0"/>
        <request index="1" response="1110000" foes="1111000" cont="1"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000011" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="I1" type="priority" x="1087.82" y="193.25" incLanes="I0I1_0 I0I1_1 J1I1_0 I2I1_0 H1I1_0" intLanes=":I1_0_0 :I1_1_0 :I1_1_1 :I1_14_0 :I1_4_0 :I1_5_0 :I1_5_1 :I1_7_0 :I1_8_0 :I1_9_0 :I1_15_0 :I1_11_0 :I1_12_0 :I1_13_0" shape="1083.68,181.84 1093.07,183.81 1092.96,186.20 1093.30,186.90 1093.90,187.27 1094.77,187.32 1095.89,187.05 1098.00,193.09 1095.99,193.91 1094.38,194.81 1093.17,195.81 1092.36,196.90 1091.95,198.09 1091.95,199.36 1082.45,200.75 1081.50,197.62 1080.71,196.44 1079.71,195.51 1078.50,194.83 1077.08,194.41 1078.93,184.98 1081.20,184.98 1082.08,184.58 1082.78,183.93 1083.32,183.01">
        <request index="0"  response="00000000000000" foes="00000001100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110011100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110011100000" cont="0"/>
        <request index="3"  response="00001100000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001000000000" foes="10001000000000" cont="0"/>
        <request index="5"  response="00011000001111" foes="10011000001111" cont="0"/>
        <request index="6"  response="00011000001111" foes="10011000001111" cont="0"/>
        <request index="7"  response="01011000001110" foes="01011000001110" cont="0"/>
        <request index="8"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000011111000" cont="0"/>
        <request index="10" response="00000000000110" foes="11000011100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011110001110" cont="0"/>
        <request index="13" response="00011001111110" foes="00011001111110" cont="0"/>
    </junction>
    <junction id="I2" type="priority" x="1104.74" y="309.17" incLanes="J2I2_0 J2I2_1 I3I2_0 H2I2_0 I1I2_0 I1I2_1" intLanes=":I2_0_0 :I2_1_0 :I2_1_1 :I2_14_0 :I2_4_0 :I2_5_0 :I2_6_0 :I2_7_0 :I2_8_0 :I2_8_1 :I2_10_0 :I2_11_0 :I2_12_0 :I2_13_0" shape="1111.91,302.95 1111.58,315.75 1109.34,316.13 1108.53,316.67 1107.93,317.43 1107.54,318.42 1107.36,319.64 1100.97,319.28 1100.54,316.05 1099.83,315.05 1098.80,314.44 1097.43,314.25 1095.74,314.46 1093.65,305.10 1095.75,304.17 1096.43,303.45 1096.86,302.56 1097.04,301.49 1096.97,300.26 1106.47,298.87 1107.33,301.08 1108.12,301.87 1109.15,302.44 1110.41,302.80">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11100000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11100000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11000000000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="10000000001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01000000001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="01000000001000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="0"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00011111001110" cont="0"/>
        <request index="13" response="00000000000000" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="I3" type="priority" x="1095.08" y="482.14" incLanes="I2I3_0 J3I3_0 J3I3_1 I4I3_0 H3I3_0 H3I3_1" intLanes=":I3_0_0 :I3_1_0 :I3_1_1 :I3_3_0 :I3_4_0 :I3_5_0 :I3_5_1 :I3_14_0 :I3_8_0 :I3_9_0 :I3_10_0 :I3_11_0 :I3_12_0 :I3_15_0" shape="1092.67,467.84 1099.06,468.19 1099.32,470.17 1099.74,470.65 1100.37,470.79 1101.19,470.59 1102.22,470.05 1107.35,478.16 1104.59,480.08 1102.34,482.04 1100.59,484.02 1099.35,486.03 1098.62,488.08 1098.40,490.15 1088.80,490.29 1088.18,487.80 1087.42,486.69 1086.38,485.66 1085.04,484.73 1083.41,483.88 1088.69,472.22 1090.76,472.47 1091.51,471.95 1092.08,471.00 1092.47,469.63">
        <request index="0"  response="00000001100000" foes="00000001100000" cont="0"/>
        <request index="1"  response="11100011100000" foes="11110011100000" cont="0"/>
        <request index="2"  response="11100011100000" foes="11110011100000" cont="0"/>
        <request index="3"  response="11001111100000" foes="11001111100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001000000000" cont="0"/>
        <request index="5"  response="00000000000000" foes="10011000001111" cont="0"/>
        <request index="6"  response="00000000000000" foes="10011000001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="01011000001110" cont="1"/>
        <request index="8"  response="01000000000000" foes="01000000001000" cont="0"/>
        <request index="9"  response="11000011110000" foes="11000011111000" cont="0"/>
        <request index="10" response="11000011100110" foes="11000011100110" cont="0"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00011110001110" cont="0"/>
        <request index="13" response="00000001110000" foes="00011001111110" cont="1"/>
    </junction>
    <junction id="I4" type="priority" x="1096.89" y="603.37" incLanes="J4I4_0 J4I4_1 I5I4_0 I5I4_1 H4I4_0 H4I4_1 I3I4_0 I3I4_1" intLanes=":I4_0_0 :I4_1_0 :I4_2_0 :I4_3_0 :I4_4_0 :I4_13_0 :I4_6_0 :I4_7_0 :I4_8_0 :I4_9_0 :I4_10_0 :I4_10_1 :I4_14_0" shape="1104.47,594.70 1106.97,603.97 1104.67,605.41 1103.74,606.70 1102.95,608.36 1102.30,610.39 1101.79,612.80 1089.17,610.67 1088.69,607.99 1087.75,606.62 1086.35,605.23 1084.49,603.81 1082.16,602.37 1086.90,594.02 1088.83,594.67 1089.49,594.50 1089.97,594.00 1090.24,593.16 1090.32,592.00 1099.92,591.85 1100.45,593.97 1101.09,594.59 1101.97,594.92 1103.09,594.96">
        <request index="0"  response="0000000010000" foes="0000100010000" cont="0"/>
        <request index="1"  response="1111000110000" foes="1111100110000" cont="0"/>
        <request index="2"  response="1110010110000" foes="1110010110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000010000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000110000111" cont="0"/>
        <request index="5"  response="0111000000000" foes="0111110000110" cont="1"/>
        <request index="6"  response="0110000000000" foes="0110000000000" cont="0"/>
        <request index="7"  response="1110000111000" foes="1110000111100" cont="0"/>
        <request index="8"  response="1110000110011" foes="1110000110011" cont="0"/>
        <request index="9"  response="0000000000000" foes="0000000100010" cont="0"/>
        <request index="10" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="11" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000000011000" foes="0000110011110" cont="1"/>
    </junction>
    <junction id="I5" type="priority" x="1076.48" y="724.32" incLanes="I4I5_0 I4I5_1 J5I5_0 I6I5_0 H5I5_0" intLanes=":I5_0_0 :I5_1_0 :I5_1_1 :I5_13_0 :I5_4_0 :I5_5_0 :I5_6_0 :I5_7_0 :I5_8_0 :I5_14_0 :I5_10_0 :I5_11_0 :I5_12_0" shape="1071.46,715.61 1084.08,717.74 1084.15,719.97 1084.58,720.78 1085.26,721.40 1086.20,721.81 1087.40,722.02 1086.87,728.40 1084.55,728.33 1082.62,728.54 1081.08,729.04 1079.93,729.82 1079.18,730.89 1078.82,732.23 1069.28,731.17 1069.08,728.94 1068.61,728.14 1067.89,727.55 1066.93,727.17 1065.72,727.00 1066.04,720.60 1068.66,720.15 1069.66,719.47 1070.47,718.48 1071.06,717.20">
        <request index="0"  response="0000000000000" foes="0001000100000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111001100000" cont="0"/>
        <request index="2"  response="0000000000000" foes="1111001100000" cont="0"/>
        <request index="3"  response="0000110000000" foes="1100111100000" cont="1"/>
        <request index="4"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="5"  response="0001100001111" foes="1001100001111" cont="0"/>
        <request index="6"  response="0101100001110" foes="0101100001110" cont="0"/>
        <request index="7"  response="0000000000000" foes="0100000001000" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100001101000" cont="0"/>
        <request index="9"  response="0000000000111" foes="1100001100111" cont="1"/>
        <request index="10" response="0000000000110" foes="0000000000110" cont="0"/>
        <request index="11" response="0001110001110" foes="0001111001110" cont="0"/>
        <request index="12" response="0001100101110" foes="0001100101110" cont="0"/>
    </junction>
    <junction id="I6" type="priority" x="1063.43" y="841.31" incLanes="I5I6_0 I5I6_1 J6I6_0 J6I6_1 I7I6_0 H6I6_0" intLanes=":I6_0_0 :I6_1_0 :I6_1_1 :I6_3_0 :I6_4_0 :I6_5_0 :I6_13_0 :I6_7_0 :I6_8_0 :I6_9_0 :I6_10_0 :I6_11_0 :I6_12_0" shape="1058.30,829.55 1067.84,830.61 1068.04,832.79 1068.51,833.52 1069.22,834.01 1070.18,834.26 1071.39,834.28 1072.12,843.85 1069.59,844.49 1068.79,845.10 1068.30,845.91 1068.13,846.91 1068.27,848.11 1058.92,850.26 1058.29,848.10 1057.47,846.27 1056.45,844.76 1055.25,843.58 1053.85,842.74 1052.26,842.21 1053.58,835.95 1055.85,835.61 1056.72,834.77 1057.42,833.47 1057.95,831.73">
        <request index="0"  response="0000000000000" foes="0001000100000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111001100000" cont="0"/>
        <request index="2"  response="0000000000000" foes="1111001100000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1100111100000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000100000000" cont="0"/>
        <request index="5"  response="0000000001111" foes="1001100001111" cont="0"/>
        <request index="6"  response="0000000001110" foes="0101100001110" cont="1"/>
        <request index="7"  response="0000000001000" foes="0100000001000" cont="0"/>
        <request index="8"  response="0000001111000" foes="1100001111000" cont="0"/>
        <request index="9"  response="0000001100111" foes="1100001100111" cont="0"/>
        <request index="10" response="0000000000110" foes="0000000000110" cont="0"/>
        <request index="11" response="0001111001110" foes="0001111001110" cont="0"/>
        <request index="12" response="0001100111110" foes="0001100111110" cont="0"/>
    </junction>
    <junction id="I7" type="priority" x="1095.09" y="979.29" incLanes="J7I7_0 J7I7_1 I8I7_0 I8I7_1 H7I7_0 I6I7_0 I6I7_1" intLanes=":I7_0_0 :I7_1_0 :I7_2_0 :I7_3_0 :I7_4_0 :I7_13_0 :I7_6_0 :I7_7_0 :I7_8_0 :I7_9_0 :I7_10_0 :I7_10_1 :I7_14_0" shape="1105.76,973.29 1105.40,982.88 1103.17,983.24 1102.38,983.77 1101.81,984.52 1101.45,985.51 1101.31,986.73 1088.51,986.41 1088.01,984.14 1087.34,983.34 1086.38,982.76 1085.14,982.39 1083.62,982.25 1083.75,975.85 1085.86,975.37 1086.48,974.73 1086.83,973.82 1086.89,972.65 1086.67,971.20 1096.02,969.06 1097.50,971.26 1098.91,972.06 1100.75,972.67 1103.04,973.08">
        <request index="0"  response="0000000010000" foes="0000100010000" cont="0"/>
        <request index="1"  response="1111000110000" foes="1111100110000" cont="0"/>
        <request index="2"  response="1110010110000" foes="1110010110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000010000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000110000111" cont="0"/>
        <request index="5"  response="0111000000000" foes="0111110000110" cont="1"/>
        <request index="6"  response="0110000000000" foes="0110000000000" cont="0"/>
        <request index="7"  response="1110000111000" foes="1110000111100" cont="0"/>
        <request index="8"  response="1110000110011" foes="1110000110011" cont="0"/>
        <request index="9"  response="0000000000000" foes="0000000100010" cont="0"/>
        <request index="10" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="11" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000000011000" foes="0000110011110" cont="1"/>
    </junction>
    <junction id="I8" type="priority" x="1092.65" y="1076.87" incLanes="I7I8_0 I7I8_1 J8I8_0 H8I8_0" intLanes=":I8_0_0 :I8_0_1 :I8_2_0 :I8_3_0 :I8_4_0 :I8_4_1 :I8_6_0 :I8_6_1 :I8_8_0" shape="1086.46,1068.26 1099.26,1068.58 1099.53,1072.20 1099.95,1073.54 1100.57,1074.56 1101.37,1075.26 1102.36,1075.65 1100.38,1085.04 1096.36,1084.02 1093.37,1083.05 1090.88,1082.26 1088.40,1081.79 1085.40,1081.78 1081.37,1082.37 1079.51,1072.95 1081.61,1072.44 1083.33,1071.83 1084.68,1071.10 1085.65,1070.26 1086.25,1069.32">
        <request index="0" response="000000000" foes="000110000" cont="0"/>
        <request index="1" response="000000000" foes="000110000" cont="0"/>
        <request index="2" response="000000000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000111" foes="100000111" cont="0"/>
        <request index="5" response="000000111" foes="100000111" cont="0"/>
        <request index="6" response="000000100" foes="000000100" cont="0"/>
        <request index="7" response="000000100" foes="000000100" cont="0"/>
        <request index="8" response="000110100" foes="000110100" cont="0"/>
    </junction>
    <junction id="J0" type="priority" x="1211.04" y="42.37" incLanes="J1J0_0 J1J0_1 I0J0_0" intLanes=":J0_0_0 :J0_0_1 :J0_2_0" shape="1218.17,42.65 1209.40,46.56 1205.60,37.74 1208.37,36.84 1210.87,36.62 1213.10,37.09 1215.06,38.26 1216.75,40.11">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1" type="priority" x="1252.65" y="135.78" incLanes="J2J1_0 J2J1_1 I1J1_0 J0J1_0" intLanes=":J1_0_0 :J1_0_1 :J1_7_0 :J1_3_0 :J1_4_0 :J1_5_0 :J1_6_0" shape="1257.09,147.87 1244.47,145.73 1244.42,143.69 1244.03,143.10 1243.39,142.81 1242.50,142.81 1241.36,143.10 1239.26,137.06 1241.98,135.99 1244.11,134.90 1245.64,133.78 1246.58,132.63 1246.93,131.45 1246.68,130.25 1255.45,126.34 1257.22,130.62 1258.23,133.94 1258.60,136.81 1258.44,139.75 1257.90,143.27">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1100000" foes="1110000" cont="1"/>
        <request index="3" response="0000000" foes="0000000" cont="0"/>
        <request index="4" response="1000111" foes="1000111" cont="0"/>
        <request index="5" response="0000000" foes="0000100" cont="0"/>
        <request index="6" response="0000000" foes="0010100" cont="0"/>
    </junction>
    <junction id="J2" type="priority" x="1222.73" y="312.20" incLanes="J1J2_0 J1J2_1 J3J2_0 I2J2_0 I2J2_1" intLanes=":J2_0_0 :J2_0_1 :J2_2_0 :J2_3_0 :J2_3_1 :J2_5_0 :J2_6_0 :J2_7_0" shape="1217.93,302.24 1230.55,304.38 1229.74,308.16 1228.93,311.00 1228.29,313.36 1227.99,315.71 1228.21,318.48 1229.11,322.15 1222.99,324.02 1221.20,320.97 1219.80,319.88 1218.06,319.08 1215.97,318.58 1213.55,318.37 1213.88,305.57 1215.87,305.24 1216.63,304.78 1217.22,304.13 1217.65,303.28">
        <request index="0" response="00000000" foes="00100000" cont="0"/>
        <request index="1" response="00000000" foes="00100000" cont="0"/>
        <request index="2" response="11000000" foes="11100000" cont="0"/>
        <request index="3" response="10000000" foes="10000000" cont="0"/>
        <request index="4" response="10000000" foes="10000000" cont="0"/>
        <request index="5" response="10000111" foes="10000111" cont="0"/>
        <request index="6" response="00000000" foes="00000100" cont="0"/>
        <request index="7" response="00000000" foes="00111100" cont="0"/>
    </junction>
    <junction id="J3" type="priority" x="1245.51" y="386.95" incLanes="J4J3_0 I3J3_0 J2J3_0" intLanes=":J3_0_0 :J3_6_0 :J3_2_0 :J3_3_0 :J3_4_0 :J3_5_0" shape="1249.71,395.65 1243.35,396.36 1242.73,394.39 1242.17,393.92 1241.45,393.78 1240.57,393.98 1239.52,394.53 1234.39,386.41 1236.31,385.07 1237.80,383.75 1238.88,382.43 1239.54,381.12 1239.78,379.83 1239.60,378.55 1245.73,376.68 1246.93,380.64 1247.77,383.58 1248.37,386.03 1248.82,388.51 1249.23,391.54">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="100000" foes="101000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J4" type="priority" x="1264.78" y="558.10" incLanes="J5J4_0 I4J4_0 J3J4_0" intLanes=":J4_0_0 :J4_6_0 :J4_2_0 :J4_3_0 :J4_4_0 :J4_5_0" shape="1263.39,569.18 1257.53,566.59 1258.00,564.67 1257.78,564.11 1257.25,563.80 1256.42,563.76 1255.29,563.97 1252.79,554.70 1255.26,553.92 1257.26,553.04 1258.78,552.06 1259.83,550.99 1260.39,549.81 1260.48,548.53 1266.84,547.82 1267.31,552.45 1267.46,555.93 1267.21,558.82 1266.49,561.63 1265.25,564.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="100000" foes="101000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J5" type="priority" x="1187.35" y="733.55" incLanes="J4J5_0 J6J5_0 I5J5_0" intLanes=":J5_0_0 :J5_1_0 :J5_2_0 :J5_6_0 :J5_4_0 :J5_5_0" shape="1186.58,727.37 1192.44,729.95 1191.26,732.94 1191.03,734.07 1191.01,735.22 1191.17,736.60 1191.49,738.40 1185.19,739.55 1184.55,737.85 1184.01,737.23 1183.34,736.76 1182.54,736.44 1181.59,736.28 1182.12,729.90 1184.05,729.74 1184.85,729.40 1185.53,728.90 1186.11,728.22">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J6" type="priority" x="1204.99" y="830.44" incLanes="J7J6_0 I6J6_0 J5J6_0" intLanes=":J6_0_0 :J6_6_0 :J6_2_0 :J6_3_0 :J6_4_0 :J6_5_0" shape="1208.71,837.39 1202.33,837.87 1201.65,835.69 1200.94,834.96 1200.00,834.48 1198.81,834.24 1197.38,834.23 1196.64,824.66 1198.78,824.05 1199.45,823.45 1199.87,822.64 1200.02,821.63 1199.91,820.42 1206.21,819.27 1206.92,823.11 1207.44,825.94 1207.82,828.29 1208.13,830.64 1208.41,833.51">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="100000" foes="101000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J7" type="priority" x="1216.33" y="983.86" incLanes="J8J7_0 J8J7_1 I7J7_0 J6J7_0" intLanes=":J7_0_0 :J7_6_0 :J7_2_0 :J7_3_0 :J7_4_0 :J7_5_0" shape="1224.00,985.87 1212.10,990.57 1210.84,988.48 1210.00,987.74 1209.02,987.19 1207.89,986.85 1206.63,986.70 1206.99,977.10 1210.06,976.29 1211.07,975.16 1211.73,973.55 1212.05,971.47 1212.02,968.90 1218.40,968.43 1218.81,972.30 1219.40,975.12 1220.19,977.38 1221.21,979.59 1222.47,982.25">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="100000" foes="101000" cont="1"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="001010" cont="0"/>
    </junction>
    <junction id="J8" type="priority" x="1267.61" y="1113.74" incLanes="I8J8_0 I8J8_1 J7J8_0 J7J8_1" intLanes=":J8_0_0 :J8_0_1 :J8_2_0" shape="1252.80,1117.16 1254.78,1107.77 1256.79,1107.81 1257.35,1107.45 1257.61,1106.85 1257.57,1105.98 1257.23,1104.87 1269.13,1100.17 1271.12,1106.83 1271.23,1111.96 1269.45,1115.56 1265.79,1117.63 1260.24,1118.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":A2_6_0" type="internal" x="75.60" y="289.36" incLanes=":A2_5_0 A3A2_0 A3A2_1" intLanes=":A2_1_0 :A2_2_0 :A2_3_0"/>
    <junction id=":A3_8_0" type="internal" x="40.62" y="388.75" incLanes=":A3_2_0 A4A3_0 A4A3_1" intLanes=":A3_4_0 :A3_5_0 :A3_6_0 :A3_6_1"/>
    <junction id=":A4_8_0" type="internal" x="67.61" y="533.36" incLanes=":A4_7_0 A5A4_0 A5A4_1" intLanes=":A4_1_0 :A4_3_0 :A4_3_1"/>
    <junction id=":A5_7_0" type="internal" x="103.35" y="702.95" incLanes=":A5_6_0 A6A5_0" intLanes=":A5_1_0 :A5_2_0 :A5_3_0"/>
    <junction id=":A6_9_0" type="internal" x="57.60" y="787.25" incLanes=":A6_2_0 A7A6_0 A7A6_1" intLanes=":A6_4_0 :A6_4_1 :A6_6_0 :A6_6_1 :A6_8_0"/>
    <junction id=":A7_8_0" type="internal" x="1.93" y="927.98" incLanes=":A7_1_0 A8A7_0 A8A7_1" intLanes=":A7_4_0 :A7_5_0 :A7_6_0 :A7_6_1"/>
    <junction id=":B0_8_0" type="internal" x="160.53" y="57.44" incLanes=":B0_2_0 A0B0_0 A0B0_1" intLanes=":B0_4_0 :B0_6_0 :B0_6_1"/>
    <junction id=":B1_13_0" type="internal" x="197.53" y="163.41" incLanes=":B1_6_0 B0B1_0 B0B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_14_0" type="internal" x="195.81" y="155.92" incLanes=":B1_12_0 B2B1_0" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_8_0 :B1_9_0"/>
    <junction id=":B2_15_0" type="internal" x="181.59" y="301.52" incLanes=":B2_10_0 C2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_6_0 :B2_12_0 :B2_12_1 :B2_14_0"/>
    <junction id=":B3_15_0" type="internal" x="210.64" y="471.73" incLanes=":B3_7_0 B2B3_0 B2B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_2_1 :B3_9_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_12_1"/>
    <junction id=":B3_16_0" type="internal" x="210.57" y="459.58" incLanes=":B3_14_0 B4B3_0 B4B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_2_1 :B3_4_0 :B3_4_1 :B3_6_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B4_15_0" type="internal" x="135.93" y="546.47" incLanes=":B4_1_0 A4B4_0 A4B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_10_0 :B4_10_1 :B4_12_0 :B4_13_0 :B4_14_0"/>
    <junction id=":B4_15_1" type="internal" x="142.19" y="541.95" incLanes=":B4_1_1 A4B4_0 A4B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_10_0 :B4_10_1 :B4_12_0 :B4_13_0 :B4_14_0"/>
    <junction id=":B4_16_0" type="internal" x="142.86" y="541.33" incLanes=":B4_3_0 A4B4_0 A4B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_13_0 :B4_14_0"/>
    <junction id=":B5_14_0" type="internal" x="204.65" y="713.57" incLanes=":B5_2_0 B4B5_0 B4B5_1" intLanes=":B5_4_0 :B5_4_1 :B5_6_0 :B5_7_0 :B5_8_0 :B5_11_0 :B5_11_1 :B5_13_0"/>
    <junction id=":B6_15_0" type="internal" x="182.73" y="798.61" incLanes=":B6_3_0 B7B6_0 B7B6_1" intLanes=":B6_5_0 :B6_5_1 :B6_7_0 :B6_8_0 :B6_9_0 :B6_12_0 :B6_12_1 :B6_14_0"/>
    <junction id=":B6_16_0" type="internal" x="181.36" y="811.08" incLanes=":B6_10_0 B5B6_0 B5B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_5_0 :B6_5_1 :B6_7_0 :B6_12_0 :B6_12_1 :B6_14_0"/>
    <junction id=":B7_14_0" type="internal" x="134.93" y="947.23" incLanes=":B7_2_0 B8B7_0 B8B7_1" intLanes=":B7_4_0 :B7_4_1 :B7_6_0 :B7_7_0 :B7_8_0 :B7_8_1 :B7_12_0 :B7_13_0"/>
    <junction id=":B7_15_0" type="internal" x="134.83" y="960.10" incLanes=":B7_10_0 B6B7_0 B6B7_1" intLanes=":B7_0_0 :B7_1_0 :B7_4_0 :B7_4_1 :B7_6_0 :B7_12_0 :B7_13_0"/>
    <junction id=":B8_8_0" type="internal" x="143.57" y="1075.64" incLanes=":B8_5_0 C8B8_0 C8B8_1" intLanes=":B8_1_0 :B8_1_1 :B8_7_0"/>
    <junction id=":C1_14_0" type="internal" x="326.09" y="164.82" incLanes=":C1_2_0 C0C1_0 C0C1_1" intLanes=":C1_4_0 :C1_4_1 :C1_6_0 :C1_7_0 :C1_8_0 :C1_11_0 :C1_11_1 :C1_13_0"/>
    <junction id=":C2_14_0" type="internal" x="279.63" y="305.55" incLanes=":C2_2_0 C3C2_0" intLanes=":C2_4_0 :C2_4_1 :C2_6_0 :C2_7_0 :C2_8_0 :C2_11_0 :C2_11_1 :C2_13_0"/>
    <junction id=":C2_15_0" type="internal" x="279.01" y="313.66" incLanes=":C2_9_0 C1C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_4_1 :C2_6_0 :C2_11_0 :C2_11_1 :C2_13_0"/>
    <junction id=":C3_14_0" type="internal" x="287.11" y="446.15" incLanes=":C3_9_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C4_15_0" type="internal" x="306.68" y="549.61" incLanes=":C4_2_0 C3C4_0 C3C4_1" intLanes=":C4_4_0 :C4_4_1 :C4_6_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_12_0 :C4_12_1 :C4_14_0"/>
    <junction id=":C5_13_0" type="internal" x="280.13" y="743.23" incLanes=":C5_3_0 C6C5_0" intLanes=":C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_11_0 :C5_12_0"/>
    <junction id=":C6_12_0" type="internal" x="360.17" y="842.35" incLanes=":C6_2_0 B6C6_0" intLanes=":C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C6_13_0" type="internal" x="341.05" y="842.90" incLanes=":C6_8_0 D6C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_4_0 :C6_5_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C7_15_0" type="internal" x="347.18" y="951.20" incLanes=":C7_7_0 B7C7_0" intLanes=":C7_1_0 :C7_1_1 :C7_3_0 :C7_9_0 :C7_9_1 :C7_11_0 :C7_12_0 :C7_13_0"/>
    <junction id=":C7_16_0" type="internal" x="337.59" y="952.17" incLanes=":C7_14_0 D7C7_0 D7C7_1" intLanes=":C7_1_0 :C7_1_1 :C7_3_0 :C7_4_0 :C7_5_0 :C7_5_1 :C7_9_0 :C7_9_1 :C7_11_0"/>
    <junction id=":D0_7_0" type="internal" x="455.09" y="-0.29" incLanes=":D0_1_0 C0D0_0 C0D0_1" intLanes=":D0_3_0 :D0_4_0 :D0_4_1 :D0_6_0"/>
    <junction id=":D1_14_0" type="internal" x="438.96" y="166.91" incLanes=":D1_2_0 D2D1_0" intLanes=":D1_4_0 :D1_4_1 :D1_6_0 :D1_7_0 :D1_8_0 :D1_11_0 :D1_11_1 :D1_13_0"/>
    <junction id=":D1_15_0" type="internal" x="439.15" y="175.22" incLanes=":D1_9_0 D0D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_4_1 :D1_6_0 :D1_11_0 :D1_11_1 :D1_13_0"/>
    <junction id=":D2_12_0" type="internal" x="432.37" y="358.70" incLanes=":D2_5_0 C2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0"/>
    <junction id=":D2_13_0" type="internal" x="426.29" y="358.25" incLanes=":D2_11_0 E2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0"/>
    <junction id=":D3_14_0" type="internal" x="446.11" y="492.06" incLanes=":D3_6_0 E3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_8_0 :D3_8_1 :D3_10_0 :D3_11_0 :D3_12_0"/>
    <junction id=":D4_16_0" type="internal" x="448.18" y="580.03" incLanes=":D4_7_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1"/>
    <junction id=":D4_17_0" type="internal" x="437.73" y="581.38" incLanes=":D4_15_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_9_0 :D4_9_1 :D4_11_0"/>
    <junction id=":D5_13_0" type="internal" x="434.90" y="683.10" incLanes=":D5_2_0 D6D5_0 D6D5_1" intLanes=":D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_7_1 :D5_11_0 :D5_12_0"/>
    <junction id=":D5_14_0" type="internal" x="435.32" y="692.07" incLanes=":D5_9_0 D4D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_4_0 :D5_5_0 :D5_11_0 :D5_12_0"/>
    <junction id=":D6_16_0" type="internal" x="430.90" y="827.41" incLanes=":D6_11_0 E6D6_0 E6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_5_0 :D6_5_1 :D6_7_0 :D6_13_0 :D6_13_1 :D6_15_0"/>
    <junction id=":D7_13_0" type="internal" x="449.56" y="975.75" incLanes=":D7_6_0 D6D7_0 D6D7_1" intLanes=":D7_1_0 :D7_1_1 :D7_3_0 :D7_8_0 :D7_9_0 :D7_10_0 :D7_11_0"/>
    <junction id=":D7_14_0" type="internal" x="445.97" y="964.51" incLanes=":D7_12_0 D8D7_0" intLanes=":D7_1_0 :D7_1_1 :D7_3_0 :D7_4_0 :D7_5_0 :D7_8_0 :D7_9_0"/>
    <junction id=":D8_6_0" type="internal" x="469.24" y="1104.55" incLanes=":D8_3_0 E8D8_0 E8D8_1" intLanes=":D8_0_0 :D8_1_0 :D8_5_0"/>
    <junction id=":E0_8_0" type="internal" x="620.42" y="22.62" incLanes=":E0_4_0 F0E0_0 F0E0_1" intLanes=":E0_0_0 :E0_0_1 :E0_2_0 :E0_6_0 :E0_6_1"/>
    <junction id=":E1_15_0" type="internal" x="603.81" y="176.82" incLanes=":E1_3_0 E2E1_0 E2E1_1" intLanes=":E1_5_0 :E1_6_0 :E1_7_0 :E1_8_0 :E1_8_1 :E1_12_0 :E1_12_1 :E1_14_0"/>
    <junction id=":E1_16_0" type="internal" x="603.08" y="195.38" incLanes=":E1_10_0 E0E1_0 E0E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_6_0 :E1_12_0 :E1_12_1 :E1_14_0"/>
    <junction id=":E2_14_0" type="internal" x="572.34" y="328.29" incLanes=":E2_3_0 E3E2_0" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_12_0 :E2_13_0"/>
    <junction id=":E2_15_0" type="internal" x="573.30" y="339.36" incLanes=":E2_10_0 E1E2_0 E1E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_12_0 :E2_13_0"/>
    <junction id=":E3_14_0" type="internal" x="593.54" y="455.11" incLanes=":E3_6_0 E2E3_0 E2E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_8_0 :E3_9_0 :E3_10_0 :E3_11_0 :E3_11_1"/>
    <junction id=":E3_15_0" type="internal" x="591.50" y="444.41" incLanes=":E3_13_0 E4E3_0" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_8_0 :E3_9_0"/>
    <junction id=":E4_16_0" type="internal" x="597.73" y="568.40" incLanes=":E4_7_0 E3E4_0 E3E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_9_0 :E4_9_1 :E4_11_0 :E4_12_0 :E4_13_0 :E4_13_1"/>
    <junction id=":E4_17_0" type="internal" x="594.49" y="558.11" incLanes=":E4_15_0 E5E4_0 E5E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_9_0 :E4_9_1 :E4_11_0"/>
    <junction id=":E5_14_0" type="internal" x="625.73" y="694.38" incLanes=":E5_6_0 E4E5_0 E4E5_1" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_8_0 :E5_9_0 :E5_10_0 :E5_11_0 :E5_11_1"/>
    <junction id=":E5_15_0" type="internal" x="623.88" y="681.50" incLanes=":E5_13_0 E6E5_0" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_4_0 :E5_5_0 :E5_8_0 :E5_9_0"/>
    <junction id=":E6_13_0" type="internal" x="561.33" y="846.07" incLanes=":E6_6_0 D6E6_0" intLanes=":E6_1_0 :E6_2_0 :E6_8_0 :E6_9_0 :E6_10_0 :E6_11_0"/>
    <junction id=":E6_14_0" type="internal" x="551.74" y="846.74" incLanes=":E6_12_0 F6E6_0 F6E6_1" intLanes=":E6_1_0 :E6_2_0 :E6_3_0 :E6_4_0 :E6_4_1 :E6_8_0 :E6_9_0"/>
    <junction id=":E7_12_0" type="internal" x="582.68" y="1025.90" incLanes=":E7_4_0 F7E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_2_0 :E7_7_0 :E7_8_0 :E7_11_0"/>
    <junction id=":E7_13_0" type="internal" x="582.20" y="1026.77" incLanes=":E7_5_0 F7E7_0" intLanes=":E7_1_0 :E7_2_0 :E7_7_0 :E7_8_0 :E7_9_0 :E7_10_0"/>
    <junction id=":F1_15_0" type="internal" x="704.05" y="98.21" incLanes=":F1_3_0 F2F1_0 F2F1_1" intLanes=":F1_5_0 :F1_6_0 :F1_7_0 :F1_8_0 :F1_8_1 :F1_12_0 :F1_13_0 :F1_13_1"/>
    <junction id=":F1_16_0" type="internal" x="700.04" y="123.09" incLanes=":F1_10_0 F0F1_0 F0F1_1" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_5_0 :F1_6_0 :F1_12_0 :F1_13_0 :F1_13_1"/>
    <junction id=":F2_13_0" type="internal" x="668.06" y="281.84" incLanes=":F2_2_0 F3F2_0" intLanes=":F2_4_0 :F2_5_0 :F2_6_0 :F2_7_0 :F2_10_0 :F2_10_1 :F2_12_0"/>
    <junction id=":F2_14_0" type="internal" x="667.98" y="288.27" incLanes=":F2_8_0 F1F2_0" intLanes=":F2_0_0 :F2_1_0 :F2_4_0 :F2_5_0 :F2_10_0 :F2_10_1 :F2_12_0"/>
    <junction id=":F3_14_0" type="internal" x="688.12" y="451.72" incLanes=":F3_6_0 G3F3_0 G3F3_1" intLanes=":F3_1_0 :F3_1_1 :F3_3_0 :F3_8_0 :F3_8_1 :F3_10_0 :F3_11_0 :F3_12_0"/>
    <junction id=":F4_13_0" type="internal" x="692.46" y="550.73" incLanes=":F4_2_0 E4F4_0" intLanes=":F4_4_0 :F4_4_1 :F4_6_0 :F4_7_0 :F4_8_0 :F4_11_0 :F4_12_0"/>
    <junction id=":F4_14_0" type="internal" x="685.62" y="550.37" incLanes=":F4_9_0 G4F4_0 G4F4_1" intLanes=":F4_0_0 :F4_1_0 :F4_4_0 :F4_4_1 :F4_6_0 :F4_11_0 :F4_12_0"/>
    <junction id=":F5_13_0" type="internal" x="725.23" y="711.42" incLanes=":F5_6_0 F4F5_0" intLanes=":F5_1_0 :F5_2_0 :F5_8_0 :F5_9_0 :F5_10_0 :F5_11_0"/>
    <junction id=":F5_14_0" type="internal" x="723.24" y="703.76" incLanes=":F5_12_0 F6F5_0 F6F5_1" intLanes=":F5_1_0 :F5_2_0 :F5_3_0 :F5_4_0 :F5_4_1 :F5_8_0 :F5_9_0"/>
    <junction id=":F6_15_0" type="internal" x="702.64" y="811.33" incLanes=":F6_3_0 F7F6_0 F7F6_1" intLanes=":F6_5_0 :F6_5_1 :F6_7_0 :F6_8_0 :F6_9_0 :F6_9_1 :F6_13_0 :F6_14_0"/>
    <junction id=":F6_16_0" type="internal" x="703.48" y="823.67" incLanes=":F6_11_0 F5F6_0 F5F6_1" intLanes=":F6_0_0 :F6_1_0 :F6_1_1 :F6_5_0 :F6_5_1 :F6_7_0 :F6_13_0 :F6_14_0"/>
    <junction id=":F7_13_0" type="internal" x="712.51" y="920.64" incLanes=":F7_5_0 F6F7_0 F6F7_1" intLanes=":F7_1_0 :F7_2_0 :F7_7_0 :F7_8_0 :F7_9_0 :F7_10_0 :F7_10_1"/>
    <junction id=":F7_14_0" type="internal" x="712.54" y="904.65" incLanes=":F7_12_0 F8F7_0" intLanes=":F7_1_0 :F7_2_0 :F7_3_0 :F7_4_0 :F7_7_0 :F7_8_0"/>
    <junction id=":G0_7_0" type="internal" x="826.96" y="96.54" incLanes=":G0_1_0 F0G0_0 F0G0_1" intLanes=":G0_3_0 :G0_4_0 :G0_5_0 :G0_5_1"/>
    <junction id=":G1_12_0" type="internal" x="853.04" y="149.03" incLanes=":G1_2_0 F1G1_0" intLanes=":G1_4_0 :G1_5_0 :G1_6_0 :G1_7_0 :G1_10_0 :G1_11_0"/>
    <junction id=":G1_13_0" type="internal" x="836.64" y="146.38" incLanes=":G1_8_0 H1G1_0" intLanes=":G1_0_0 :G1_1_0 :G1_4_0 :G1_5_0 :G1_10_0 :G1_11_0"/>
    <junction id=":G2_12_0" type="internal" x="826.91" y="325.38" incLanes=":G2_5_0 F2G2_0" intLanes=":G2_1_0 :G2_2_0 :G2_7_0 :G2_8_0 :G2_9_0 :G2_10_0"/>
    <junction id=":G2_13_0" type="internal" x="821.58" y="324.78" incLanes=":G2_11_0 H2G2_0" intLanes=":G2_1_0 :G2_2_0 :G2_3_0 :G2_4_0 :G2_7_0 :G2_8_0"/>
    <junction id=":G3_14_0" type="internal" x="823.51" y="450.56" incLanes=":G3_6_0 F3G3_0 F3G3_1" intLanes=":G3_1_0 :G3_1_1 :G3_3_0 :G3_8_0 :G3_9_0 :G3_10_0 :G3_11_0 :G3_11_1"/>
    <junction id=":G3_15_0" type="internal" x="815.31" y="452.98" incLanes=":G3_13_0 H3G3_0" intLanes=":G3_1_0 :G3_1_1 :G3_3_0 :G3_4_0 :G3_5_0 :G3_8_0 :G3_9_0"/>
    <junction id=":G4_14_0" type="internal" x="866.76" y="596.44" incLanes=":G4_3_0 G3G4_0 G3G4_1" intLanes=":G4_5_0 :G4_6_0 :G4_7_0 :G4_8_0 :G4_8_1 :G4_12_0 :G4_13_0"/>
    <junction id=":G5_13_0" type="internal" x="843.64" y="704.62" incLanes=":G5_8_0 H5G5_0 H5G5_1" intLanes=":G5_0_0 :G5_1_0 :G5_4_0 :G5_5_0 :G5_10_0 :G5_10_1 :G5_12_0"/>
    <junction id=":G6_14_0" type="internal" x="875.56" y="805.37" incLanes=":G6_5_0 H6G6_0 H6G6_1" intLanes=":G6_0_0 :G6_1_0 :G6_1_1 :G6_3_0 :G6_9_0 :G6_10_0 :G6_13_0"/>
    <junction id=":G6_14_1" type="internal" x="871.30" y="808.58" incLanes=":G6_5_1 H6G6_0 H6G6_1" intLanes=":G6_0_0 :G6_1_0 :G6_1_1 :G6_3_0 :G6_9_0 :G6_10_0 :G6_13_0"/>
    <junction id=":G6_15_0" type="internal" x="870.64" y="809.51" incLanes=":G6_7_0 H6G6_0 H6G6_1" intLanes=":G6_1_0 :G6_1_1 :G6_3_0 :G6_9_0 :G6_10_0 :G6_11_0 :G6_12_0"/>
    <junction id=":G7_14_0" type="internal" x="801.92" y="951.90" incLanes=":G7_9_0 H7G7_1" intLanes=":G7_0_0 :G7_1_0 :G7_4_0 :G7_5_0 :G7_11_0 :G7_11_1 :G7_13_0"/>
    <junction id=":G8_7_0" type="internal" x="799.74" y="1108.17" incLanes=":G8_4_0 H8G8_0 H8G8_1" intLanes=":G8_0_0 :G8_0_1 :G8_2_0 :G8_6_0"/>
    <junction id=":H1_14_0" type="internal" x="956.05" y="167.94" incLanes=":H1_6_0 G1H1_0" intLanes=":H1_1_0 :H1_1_1 :H1_3_0 :H1_8_0 :H1_8_1 :H1_10_0 :H1_11_0 :H1_12_0"/>
    <junction id=":H1_15_0" type="internal" x="949.81" y="166.29" incLanes=":H1_13_0 I1H1_0" intLanes=":H1_1_0 :H1_1_1 :H1_3_0 :H1_4_0 :H1_5_0 :H1_8_0 :H1_8_1 :H1_10_0"/>
    <junction id=":H2_13_0" type="internal" x="990.98" y="333.26" incLanes=":H2_3_0 H1H2_1" intLanes=":H2_5_0 :H2_6_0 :H2_7_0 :H2_8_0 :H2_11_0 :H2_12_0"/>
    <junction id=":H3_13_0" type="internal" x="968.12" y="423.50" incLanes=":H3_5_0 G3H3_0 G3H3_1" intLanes=":H3_1_0 :H3_2_0 :H3_7_0 :H3_8_0 :H3_9_0 :H3_10_0 :H3_10_1"/>
    <junction id=":H3_14_0" type="internal" x="957.21" y="422.57" incLanes=":H3_12_0 I3H3_0" intLanes=":H3_1_0 :H3_2_0 :H3_3_0 :H3_4_0 :H3_7_0 :H3_8_0"/>
    <junction id=":H4_14_0" type="internal" x="975.56" y="546.52" incLanes=":H4_9_0 H5H4_1" intLanes=":H4_0_0 :H4_1_0 :H4_4_0 :H4_5_0 :H4_11_0 :H4_11_1 :H4_13_0"/>
    <junction id=":H5_14_0" type="internal" x="975.44" y="710.63" incLanes=":H5_2_0 G5H5_0 G5H5_1" intLanes=":H5_4_0 :H5_4_1 :H5_6_0 :H5_7_0 :H5_8_0 :H5_8_1 :H5_12_0 :H5_13_0"/>
    <junction id=":H6_12_0" type="internal" x="927.25" y="811.54" incLanes=":H6_5_0 G6H6_0" intLanes=":H6_1_0 :H6_2_0 :H6_7_0 :H6_8_0 :H6_9_0 :H6_10_0"/>
    <junction id=":H6_13_0" type="internal" x="920.07" y="812.03" incLanes=":H6_11_0 I6H6_0" intLanes=":H6_1_0 :H6_2_0 :H6_3_0 :H6_4_0 :H6_7_0 :H6_8_0"/>
    <junction id=":H7_12_0" type="internal" x="916.36" y="975.19" incLanes=":H7_5_0 G7H7_0" intLanes=":H7_1_0 :H7_2_0 :H7_7_0 :H7_8_0 :H7_9_0 :H7_10_0"/>
    <junction id=":H7_13_0" type="internal" x="908.60" y="974.97" incLanes=":H7_11_0 I7H7_0" intLanes=":H7_1_0 :H7_2_0 :H7_3_0 :H7_4_0 :H7_7_0 :H7_8_0"/>
    <junction id=":H8_7_0" type="internal" x="953.70" y="1104.44" incLanes=":H8_4_0 I8H8_0 I8H8_1" intLanes=":H8_0_0 :H8_1_0 :H8_1_1 :H8_6_0"/>
    <junction id=":I0_7_0" type="internal" x="1112.65" y="83.56" incLanes=":I0_1_0 H0I0_0 H0I0_1" intLanes=":I0_3_0 :I0_4_0 :I0_4_1 :I0_6_0"/>
    <junction id=":I1_14_0" type="internal" x="1088.04" y="188.46" incLanes=":I1_3_0 I2I1_0" intLanes=":I1_5_0 :I1_5_1 :I1_7_0 :I1_8_0 :I1_9_0 :I1_12_0 :I1_13_0"/>
    <junction id=":I1_15_0" type="internal" x="1089.27" y="196.37" incLanes=":I1_10_0 I0I1_0 I0I1_1" intLanes=":I1_0_0 :I1_1_0 :I1_1_1 :I1_5_0 :I1_5_1 :I1_7_0 :I1_12_0 :I1_13_0"/>
    <junction id=":I2_14_0" type="internal" x="1109.88" y="308.07" incLanes=":I2_3_0 I1I2_0 I1I2_1" intLanes=":I2_5_0 :I2_6_0 :I2_7_0 :I2_8_0 :I2_8_1 :I2_12_0 :I2_13_0"/>
    <junction id=":I3_14_0" type="internal" x="1101.43" y="476.61" incLanes=":I3_7_0 H3I3_0 H3I3_1" intLanes=":I3_1_0 :I3_1_1 :I3_3_0 :I3_9_0 :I3_10_0 :I3_11_0 :I3_12_0"/>
    <junction id=":I3_15_0" type="internal" x="1090.81" y="480.49" incLanes=":I3_13_0 J3I3_0 J3I3_1" intLanes=":I3_1_0 :I3_1_1 :I3_3_0 :I3_4_0 :I3_5_0 :I3_5_1 :I3_9_0 :I3_10_0"/>
    <junction id=":I4_13_0" type="internal" x="1096.98" y="607.87" incLanes=":I4_5_0 I3I4_0 I3I4_1" intLanes=":I4_1_0 :I4_2_0 :I4_7_0 :I4_8_0 :I4_9_0 :I4_10_0 :I4_10_1"/>
    <junction id=":I4_14_0" type="internal" x="1097.13" y="599.72" incLanes=":I4_12_0 I5I4_0" intLanes=":I4_1_0 :I4_2_0 :I4_3_0 :I4_4_0 :I4_7_0 :I4_8_0"/>
    <junction id=":I5_13_0" type="internal" x="1076.28" y="720.57" incLanes=":I5_3_0 I6I5_0" intLanes=":I5_5_0 :I5_6_0 :I5_7_0 :I5_8_0 :I5_11_0 :I5_12_0"/>
    <junction id=":I5_14_0" type="internal" x="1076.97" y="728.72" incLanes=":I5_9_0 I4I5_0 I4I5_1" intLanes=":I5_0_0 :I5_1_0 :I5_1_1 :I5_5_0 :I5_6_0 :I5_11_0 :I5_12_0"/>
    <junction id=":I6_13_0" type="internal" x="1069.56" y="839.53" incLanes=":I6_6_0 I5I6_0 I5I6_1" intLanes=":I6_1_0 :I6_1_1 :I6_3_0 :I6_8_0 :I6_9_0 :I6_10_0 :I6_11_0"/>
    <junction id=":I7_13_0" type="internal" x="1095.83" y="982.92" incLanes=":I7_5_0 I6I7_0 I6I7_1" intLanes=":I7_1_0 :I7_2_0 :I7_7_0 :I7_8_0 :I7_9_0 :I7_10_0 :I7_10_1"/>
    <junction id=":I7_14_0" type="internal" x="1094.97" y="976.95" incLanes=":I7_12_0 I8I7_0" intLanes=":I7_1_0 :I7_2_0 :I7_3_0 :I7_4_0 :I7_7_0 :I7_8_0"/>
    <junction id=":J1_7_0" type="internal" x="1252.44" y="141.53" incLanes=":J1_2_0 J0J1_0" intLanes=":J1_4_0 :J1_5_0 :J1_6_0"/>
    <junction id=":J3_6_0" type="internal" x="1246.78" y="390.98" incLanes=":J3_1_0 J2J3_0" intLanes=":J3_3_0 :J3_5_0"/>
    <junction id=":J4_6_0" type="internal" x="1263.30" y="562.04" incLanes=":J4_1_0 J3J4_0" intLanes=":J4_3_0 :J4_5_0"/>
    <junction id=":J5_6_0" type="internal" x="1188.80" y="735.54" incLanes=":J5_3_0 J4J5_0" intLanes=":J5_0_0 :J5_1_0 :J5_5_0"/>
    <junction id=":J6_6_0" type="internal" x="1206.09" y="833.51" incLanes=":J6_1_0 J5J6_0" intLanes=":J6_3_0 :J6_5_0"/>
    <junction id=":J7_6_0" type="internal" x="1218.13" y="985.53" incLanes=":J7_1_0 J6J7_0" intLanes=":J7_3_0 :J7_5_0"/>

    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="m"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="1" via=":A1_0_1" dir="s" state="m"/>
    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" dir="l" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_6_1" dir="s" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_1_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="1" via=":A0_1_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="0" via=":A2_5_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" dir="r" state="m"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" dir="l" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_7_0" dir="s" state="m"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_0_0" dir="s" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="1" via=":A3_0_1" dir="s" state="M"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_2_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" dir="l" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="1" via=":B2_12_1" dir="s" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" dir="l" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="0" via=":A2_3_0" dir="s" state="M"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_5_0" dir="s" state="M"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1" via=":A4_5_1" dir="s" state="M"/>
    <connection from="A3A4" to="A4B4" fromLane="1" toLane="1" via=":A4_7_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_8_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="1" via=":B3_9_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="1" via=":B3_10_0" dir="r" state="m"/>
    <connection from="A4A3" to="A3B3" fromLane="0" toLane="0" via=":A3_5_0" dir="l" state="M"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_6_0" dir="s" state="M"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_6_1" dir="s" state="M"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_4_0" dir="s" state="M"/>
    <connection from="A4A5" to="A5A6" fromLane="1" toLane="1" via=":A5_4_1" dir="s" state="M"/>
    <connection from="A4A5" to="A5B5" fromLane="1" toLane="0" via=":A5_6_0" dir="r" state="m"/>
    <connection from="A4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_12_0" dir="l" state="M"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_13_0" dir="s" state="M"/>
    <connection from="A4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_14_0" dir="r" state="M"/>
    <connection from="A5A4" to="A4B4" fromLane="0" toLane="0" via=":A4_2_0" dir="l" state="M"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_3_0" dir="s" state="M"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1" via=":A4_3_1" dir="s" state="M"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_0_0" dir="s" state="M"/>
    <connection from="A5A6" to="A6A7" fromLane="1" toLane="1" via=":A6_0_1" dir="s" state="M"/>
    <connection from="A5A6" to="A6B6" fromLane="1" toLane="1" via=":A6_2_0" dir="r" state="m"/>
    <connection from="A5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_7_0" dir="l" state="m"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_8_0" dir="s" state="m"/>
    <connection from="A5B5" to="B5B4" fromLane="0" toLane="1" via=":B5_9_0" dir="r" state="m"/>
    <connection from="A6A5" to="A5B5" fromLane="0" toLane="0" via=":A5_2_0" dir="l" state="M"/>
    <connection from="A6A5" to="A5A4" fromLane="0" toLane="1" via=":A5_3_0" dir="s" state="M"/>
    <connection from="A6A7" to="A7A8" fromLane="0" toLane="0" via=":A7_0_0" dir="R" state="M"/>
    <connection from="A6A7" to="A7B7" fromLane="1" toLane="0" via=":A7_1_0" dir="r" state="m"/>
    <connection from="A6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_11_0" dir="l" state="m"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_12_0" dir="s" state="m"/>
    <connection from="A6B6" to="B6C6" fromLane="1" toLane="1" via=":B6_12_1" dir="s" state="m"/>
    <connection from="A6B6" to="B6B5" fromLane="1" toLane="0" via=":B6_14_0" dir="r" state="m"/>
    <connection from="A7A6" to="A6B6" fromLane="0" toLane="0" via=":A6_6_0" dir="l" state="M"/>
    <connection from="A7A6" to="A6B6" fromLane="1" toLane="1" via=":A6_6_1" dir="l" state="M"/>
    <connection from="A7A6" to="A6A5" fromLane="1" toLane="0" via=":A6_8_0" dir="s" state="M"/>
    <connection from="A7A8" to="A8B8" fromLane="0" toLane="0" via=":A8_2_0" dir="r" state="M"/>
    <connection from="A7A8" to="A8B8" fromLane="0" toLane="1" via=":A8_2_1" dir="r" state="M"/>
    <connection from="A7B7" to="B7B8" fromLane="0" toLane="0" via=":B7_11_0" dir="l" state="m"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0" via=":B7_12_0" dir="s" state="m"/>
    <connection from="A7B7" to="B7B6" fromLane="0" toLane="1" via=":B7_13_0" dir="r" state="m"/>
    <connection from="A8A7" to="A7B7" fromLane="0" toLane="0" via=":A7_5_0" dir="l" state="M"/>
    <connection from="A8A7" to="A7A6" fromLane="0" toLane="0" via=":A7_6_0" dir="L" state="M"/>
    <connection from="A8A7" to="A7A6" fromLane="1" toLane="1" via=":A7_6_1" dir="L" state="M"/>
    <connection from="A8B8" to="B8C8" fromLane="0" toLane="0" via=":B8_3_0" dir="s" state="M"/>
    <connection from="A8B8" to="B8C8" fromLane="1" toLane="1" via=":B8_3_1" dir="s" state="M"/>
    <connection from="A8B8" to="B8B7" fromLane="1" toLane="1" via=":B8_5_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_0_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_10_0" dir="l" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="0" via=":B1_11_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" dir="l" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" dir="s" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_6_1" dir="s" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_3_0" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_1" dir="r" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_3_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="1" via=":B0_4_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="1" via=":B2_1_1" dir="s" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="1" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="1" via=":C1_9_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_1_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_4_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_11_0" dir="l" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_12_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_12_1" dir="L" state="M"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_14_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_10_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_11_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_11_1" dir="s" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="0" via=":C2_13_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_3_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="1" via=":A3_4_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_7_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_8_0" dir="s" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_8_1" dir="s" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="0" via=":B2_10_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" dir="l" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" dir="R" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_1" dir="R" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="0" via=":B4_3_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_7_0" dir="l" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" dir="s" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_9_0" dir="r" state="m"/>
    <connection from="B4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" dir="l" state="m"/>
    <connection from="B4A4" to="A4A5" fromLane="1" toLane="1" via=":A4_1_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" dir="s" state="M"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_1" dir="s" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_0" dir="R" state="M"/>
    <connection from="B4B3" to="B3A3" fromLane="1" toLane="0" via=":B3_7_0" dir="r" state="m"/>
    <connection from="B4B5" to="B5A5" fromLane="0" toLane="0" via=":B5_10_0" dir="l" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_11_0" dir="s" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_11_1" dir="s" state="M"/>
    <connection from="B4B5" to="B5C5" fromLane="1" toLane="0" via=":B5_13_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_7_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" dir="s" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="1" via=":C4_8_1" dir="s" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="1" via=":C4_10_0" dir="r" state="m"/>
    <connection from="B5A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" dir="l" state="M"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="1" via=":A5_1_0" dir="r" state="m"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="1" via=":B4_9_0" dir="L" state="m"/>
    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0" via=":B4_10_0" dir="r" state="m"/>
    <connection from="B5B4" to="B4A4" fromLane="1" toLane="1" via=":B4_10_1" dir="r" state="m"/>
    <connection from="B5B6" to="B6A6" fromLane="0" toLane="0" via=":B6_0_0" dir="l" state="M"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_1_0" dir="s" state="M"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1" via=":B6_1_1" dir="s" state="M"/>
    <connection from="B5B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_0" dir="r" state="m"/>
    <connection from="B5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_10_0" dir="s" state="m"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_11_0" dir="R" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_12_0" dir="r" state="m"/>
    <connection from="B6A6" to="A6A5" fromLane="0" toLane="0" via=":A6_3_0" dir="l" state="m"/>
    <connection from="B6A6" to="A6A7" fromLane="0" toLane="0" via=":A6_4_0" dir="r" state="m"/>
    <connection from="B6A6" to="A6A7" fromLane="1" toLane="1" via=":A6_4_1" dir="r" state="m"/>
    <connection from="B6B5" to="B5C5" fromLane="0" toLane="0" via=":B5_3_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_4_0" dir="s" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="1" via=":B5_4_1" dir="s" state="m"/>
    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0" via=":B5_6_0" dir="r" state="m"/>
    <connection from="B6B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" dir="l" state="M"/>
    <connection from="B6B7" to="B7B8" fromLane="1" toLane="0" via=":B7_1_0" dir="s" state="M"/>
    <connection from="B6B7" to="B7C7" fromLane="1" toLane="0" via=":B7_2_0" dir="r" state="m"/>
    <connection from="B6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_6_0" dir="l" state="M"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_7_0" dir="s" state="M"/>
    <connection from="B6C6" to="C6C5" fromLane="1" toLane="0" via=":C6_8_0" dir="r" state="m"/>
    <connection from="B7A7" to="A7A6" fromLane="0" toLane="0" via=":A7_2_0" dir="l" state="m"/>
    <connection from="B7A7" to="A7A6" fromLane="1" toLane="1" via=":A7_2_1" dir="l" state="m"/>
    <connection from="B7A7" to="A7A8" fromLane="1" toLane="0" via=":A7_4_0" dir="r" state="m"/>
    <connection from="B7B6" to="B6C6" fromLane="0" toLane="0" via=":B6_8_0" dir="l" state="M"/>
    <connection from="B7B6" to="B6B5" fromLane="1" toLane="0" via=":B6_9_0" dir="s" state="M"/>
    <connection from="B7B6" to="B6A6" fromLane="1" toLane="1" via=":B6_10_0" dir="r" state="m"/>
    <connection from="B7B8" to="B8A8" fromLane="0" toLane="0" via=":B8_6_0" dir="l" state="m"/>
    <connection from="B7B8" to="B8C8" fromLane="0" toLane="1" via=":B8_7_0" dir="r" state="m"/>
    <connection from="B7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_12_0" dir="l" state="M"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_13_0" dir="s" state="M"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="1" via=":C7_14_0" dir="r" state="m"/>
    <connection from="B8A8" to="A8A7" fromLane="0" toLane="0" via=":A8_0_0" dir="l" state="M"/>
    <connection from="B8A8" to="A8A7" fromLane="1" toLane="1" via=":A8_0_1" dir="l" state="M"/>
    <connection from="B8B7" to="B7C7" fromLane="0" toLane="0" via=":B7_7_0" dir="l" state="M"/>
    <connection from="B8B7" to="B7B6" fromLane="0" toLane="0" via=":B7_8_0" dir="s" state="M"/>
    <connection from="B8B7" to="B7B6" fromLane="1" toLane="1" via=":B7_8_1" dir="s" state="M"/>
    <connection from="B8B7" to="B7A7" fromLane="1" toLane="1" via=":B7_10_0" dir="r" state="m"/>
    <connection from="B8C8" to="C8D8" fromLane="0" toLane="0" via=":C8_3_0" dir="s" state="M"/>
    <connection from="B8C8" to="C8D8" fromLane="1" toLane="1" via=":C8_3_1" dir="s" state="M"/>
    <connection from="B8C8" to="C8C7" fromLane="1" toLane="0" via=":C8_5_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_1" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" dir="r" state="m"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_10_0" dir="l" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="0" via=":C1_13_0" dir="r" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" dir="l" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_4_1" dir="l" state="M"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="0" via=":D0_6_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_0_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="1" via=":B1_1_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_3_0" dir="l" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_4_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_2_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_10_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_11_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="1" via=":D1_11_1" dir="s" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_13_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_4_0" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="0" via=":B2_5_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_6_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_3_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_4_0" dir="s" state="m"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="1" via=":C1_4_1" dir="s" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_10_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" dir="s" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="1" via=":C3_11_1" dir="s" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" dir="l" state="M"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" dir="s" state="M"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="0" via=":D2_11_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_0_0" dir="l" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_1_0" dir="L" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_2_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="1" via=":B3_2_1" dir="s" state="m"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_7_0" dir="l" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_8_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_9_0" dir="r" state="m"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_11_0" dir="l" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_12_0" dir="s" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_12_1" dir="s" state="M"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_14_0" dir="r" state="M"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_7_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_8_0" dir="s" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="1" via=":D3_8_1" dir="s" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="1" via=":D3_10_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_4_0" dir="l" state="M"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_5_0" dir="s" state="m"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="1" via=":B4_5_1" dir="s" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="1" via=":B4_7_0" dir="r" state="m"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_3_0" dir="l" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_4_0" dir="s" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_4_1" dir="s" state="M"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="0" via=":C3_6_0" dir="r" state="M"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" dir="l" state="M"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_1_0" dir="s" state="M"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_1_1" dir="s" state="M"/>
    <connection from="C4C5" to="C5D5" fromLane="1" toLane="0" via=":C5_3_0" dir="r" state="m"/>
    <connection from="C4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_12_0" dir="l" state="M"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_13_0" dir="s" state="M"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_1" dir="s" state="M"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_15_0" dir="r" state="m"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" dir="l" state="M"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_1_0" dir="s" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_2_0" dir="r" state="m"/>
    <connection from="C5C4" to="C4D4" fromLane="0" toLane="0" via=":C4_3_0" dir="l" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_4_0" dir="s" state="m"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="1" via=":C4_4_1" dir="s" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" dir="r" state="m"/>
    <connection from="C5C6" to="C6B6" fromLane="0" toLane="0" via=":C6_9_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_10_0" dir="L" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="1" toLane="0" via=":C6_11_0" dir="r" state="m"/>
    <connection from="C5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_10_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_11_0" dir="s" state="m"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="1" via=":D5_12_0" dir="r" state="m"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_4_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="0" via=":B6_5_0" dir="s" state="m"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="1" via=":B6_5_1" dir="s" state="m"/>
    <connection from="C6B6" to="B6B7" fromLane="0" toLane="1" via=":B6_7_0" dir="r" state="m"/>
    <connection from="C6C5" to="C5D5" fromLane="0" toLane="0" via=":C5_7_0" dir="l" state="M"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_8_0" dir="L" state="M"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="1" via=":C5_9_0" dir="s" state="m"/>
    <connection from="C6C7" to="C7B7" fromLane="0" toLane="0" via=":C7_0_0" dir="l" state="m"/>
    <connection from="C6C7" to="C7C8" fromLane="0" toLane="0" via=":C7_1_0" dir="s" state="m"/>
    <connection from="C6C7" to="C7C8" fromLane="0" toLane="1" via=":C7_1_1" dir="s" state="m"/>
    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0" via=":C7_3_0" dir="r" state="m"/>
    <connection from="C6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_12_0" dir="l" state="M"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_13_0" dir="s" state="m"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="1" via=":D6_13_1" dir="s" state="m"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="1" via=":D6_15_0" dir="r" state="m"/>
    <connection from="C7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_3_0" dir="l" state="m"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_4_0" dir="s" state="m"/>
    <connection from="C7B7" to="B7A7" fromLane="1" toLane="1" via=":B7_4_1" dir="s" state="m"/>
    <connection from="C7B7" to="B7B8" fromLane="1" toLane="0" via=":B7_6_0" dir="r" state="m"/>
    <connection from="C7C6" to="C6D6" fromLane="0" toLane="0" via=":C6_3_0" dir="l" state="m"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_4_0" dir="R" state="m"/>
    <connection from="C7C6" to="C6B6" fromLane="1" toLane="0" via=":C6_5_0" dir="r" state="m"/>
    <connection from="C7C8" to="C8B8" fromLane="0" toLane="0" via=":C8_6_0" dir="l" state="M"/>
    <connection from="C7C8" to="C8D8" fromLane="0" toLane="0" via=":C8_7_0" dir="s" state="m"/>
    <connection from="C7C8" to="C8D8" fromLane="1" toLane="1" via=":C8_7_1" dir="s" state="m"/>
    <connection from="C7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_7_0" dir="l" state="m"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_8_0" dir="s" state="m"/>
    <connection from="C7D7" to="D7D6" fromLane="0" toLane="1" via=":D7_9_0" dir="r" state="m"/>
    <connection from="C8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_0_0" dir="l" state="M"/>
    <connection from="C8B8" to="B8A8" fromLane="0" toLane="0" via=":B8_1_0" dir="s" state="M"/>
    <connection from="C8B8" to="B8A8" fromLane="1" toLane="1" via=":B8_1_1" dir="s" state="M"/>
    <connection from="C8C7" to="C7D7" fromLane="0" toLane="0" via=":C7_8_0" dir="l" state="m"/>
    <connection from="C8C7" to="C7C6" fromLane="0" toLane="0" via=":C7_9_0" dir="s" state="m"/>
    <connection from="C8C7" to="C7C6" fromLane="0" toLane="1" via=":C7_9_1" dir="s" state="m"/>
    <connection from="C8C7" to="C7B7" fromLane="0" toLane="1" via=":C7_11_0" dir="r" state="m"/>
    <connection from="C8D8" to="D8E8" fromLane="0" toLane="0" via=":D8_2_0" dir="R" state="M"/>
    <connection from="C8D8" to="D8D7" fromLane="1" toLane="0" via=":D8_3_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="s" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="1" via=":C0_0_1" dir="s" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="1" via=":C0_2_0" dir="r" state="m"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="l" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1E1" fromLane="1" toLane="1" via=":D1_2_0" dir="r" state="m"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_5_0" dir="l" state="M"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="0" via=":E0_6_0" dir="s" state="m"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="1" via=":E0_6_1" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_0_0" dir="l" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_2_0" dir="r" state="m"/>
    <connection from="D1D0" to="D0E0" fromLane="0" toLane="0" via=":D0_2_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_3_0" dir="r" state="m"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_2_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_11_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1F1" fromLane="0" toLane="0" via=":E1_12_0" dir="R" state="m"/>
    <connection from="D1E1" to="E1F1" fromLane="1" toLane="1" via=":E1_12_1" dir="R" state="m"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_14_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_3_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="1" via=":C2_4_1" dir="s" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="m"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_7_0" dir="l" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_8_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="1" via=":D1_9_0" dir="r" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_11_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_12_0" dir="s" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="1" via=":D3_13_0" dir="r" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_11_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_12_0" dir="s" state="m"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="1" via=":E2_13_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_0_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="1" via=":C3_2_0" dir="r" state="m"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_6_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_7_0" dir="s" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="0" via=":D2_8_0" dir="r" state="m"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_1_0" dir="s" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="1" via=":D4_1_1" dir="s" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="1" via=":D4_3_0" dir="r" state="m"/>
    <connection from="D3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_7_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3F3" fromLane="1" toLane="0" via=":E3_8_0" dir="s" state="m"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="0" via=":E3_9_0" dir="r" state="m"/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_0_0" dir="l" state="M"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_1_0" dir="s" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_2_0" dir="r" state="m"/>
    <connection from="D4D3" to="D3E3" fromLane="0" toLane="0" via=":D3_3_0" dir="l" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_4_0" dir="s" state="m"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_4_1" dir="s" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="0" via=":D3_6_0" dir="r" state="m"/>
    <connection from="D4D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" dir="l" state="M"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_1_0" dir="s" state="M"/>
    <connection from="D4D5" to="D5E5" fromLane="1" toLane="0" via=":D5_2_0" dir="r" state="m"/>
    <connection from="D4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_8_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_9_0" dir="s" state="m"/>
    <connection from="D4E4" to="E4F4" fromLane="1" toLane="1" via=":E4_9_1" dir="s" state="m"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_11_0" dir="r" state="m"/>
    <connection from="D5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_4_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="1" via=":C5_5_0" dir="L" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="1" via=":C5_6_0" dir="r" state="m"/>
    <connection from="D5D4" to="D4E4" fromLane="0" toLane="0" via=":D4_8_0" dir="l" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_9_0" dir="s" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_9_1" dir="s" state="m"/>
    <connection from="D5D4" to="D4C4" fromLane="1" toLane="1" via=":D4_11_0" dir="r" state="m"/>
    <connection from="D5D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" dir="l" state="m"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_1_0" dir="s" state="m"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="1" via=":D6_1_1" dir="s" state="m"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="1" via=":D6_3_0" dir="r" state="m"/>
    <connection from="D5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_7_0" dir="l" state="m"/>
    <connection from="D5E5" to="E5F5" fromLane="0" toLane="0" via=":E5_8_0" dir="s" state="m"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="1" via=":E5_9_0" dir="r" state="m"/>
    <connection from="D6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_0_0" dir="l" state="M"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_1_0" dir="s" state="M"/>
    <connection from="D6C6" to="C6C7" fromLane="1" toLane="0" via=":C6_2_0" dir="r" state="m"/>
    <connection from="D6D5" to="D5E5" fromLane="0" toLane="0" via=":D5_6_0" dir="l" state="M"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_7_0" dir="s" state="M"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_7_1" dir="s" state="M"/>
    <connection from="D6D5" to="D5C5" fromLane="1" toLane="0" via=":D5_9_0" dir="r" state="m"/>
    <connection from="D6D7" to="D7C7" fromLane="0" toLane="0" via=":D7_10_0" dir="l" state="M"/>
    <connection from="D6D7" to="D7D8" fromLane="1" toLane="0" via=":D7_11_0" dir="s" state="M"/>
    <connection from="D6D7" to="D7E7" fromLane="1" toLane="0" via=":D7_12_0" dir="r" state="m"/>
    <connection from="D6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_10_0" dir="l" state="M"/>
    <connection from="D6E6" to="E6F6" fromLane="0" toLane="0" via=":E6_11_0" dir="s" state="M"/>
    <connection from="D6E6" to="E6E5" fromLane="1" toLane="0" via=":E6_12_0" dir="r" state="m"/>
    <connection from="D7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_4_0" dir="l" state="M"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_5_0" dir="s" state="M"/>
    <connection from="D7C7" to="C7B7" fromLane="1" toLane="1" via=":C7_5_1" dir="s" state="M"/>
    <connection from="D7C7" to="C7C8" fromLane="1" toLane="1" via=":C7_7_0" dir="r" state="m"/>
    <connection from="D7D6" to="D6E6" fromLane="0" toLane="0" via=":D6_8_0" dir="l" state="M"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_9_0" dir="s" state="m"/>
    <connection from="D7D6" to="D6D5" fromLane="1" toLane="1" via=":D6_9_1" dir="s" state="m"/>
    <connection from="D7D6" to="D6C6" fromLane="1" toLane="1" via=":D6_11_0" dir="r" state="m"/>
    <connection from="D7D8" to="D8C8" fromLane="0" toLane="0" via=":D8_4_0" dir="l" state="m"/>
    <connection from="D7D8" to="D8E8" fromLane="0" toLane="0" via=":D8_5_0" dir="r" state="m"/>
    <connection from="D7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_6_0" dir="l" state="M"/>
    <connection from="D7E7" to="E7F7" fromLane="0" toLane="0" via=":E7_7_0" dir="R" state="m"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_8_0" dir="r" state="m"/>
    <connection from="D8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_0_0" dir="L" state="m"/>
    <connection from="D8C8" to="C8B8" fromLane="0" toLane="0" via=":C8_1_0" dir="s" state="m"/>
    <connection from="D8C8" to="C8B8" fromLane="0" toLane="1" via=":C8_1_1" dir="s" state="m"/>
    <connection from="D8D7" to="D7E7" fromLane="0" toLane="0" via=":D7_4_0" dir="l" state="M"/>
    <connection from="D8D7" to="D7D6" fromLane="0" toLane="1" via=":D7_5_0" dir="s" state="M"/>
    <connection from="D8D7" to="D7C7" fromLane="0" toLane="1" via=":D7_6_0" dir="r" state="m"/>
    <connection from="D8E8" to="E8F8" fromLane="0" toLane="0" via=":E8_6_0" dir="s" state="m"/>
    <connection from="D8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_7_0" dir="r" state="m"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="s" state="M"/>
    <connection from="E0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_1_0" dir="r" state="m"/>
    <connection from="E0E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" dir="l" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_1_1" dir="s" state="M"/>
    <connection from="E0E1" to="E1F1" fromLane="1" toLane="1" via=":E1_3_0" dir="r" state="m"/>
    <connection from="E0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_5_0" dir="l" state="M"/>
    <connection from="E0F0" to="F0G0" fromLane="0" toLane="0" via=":F0_6_0" dir="s" state="m"/>
    <connection from="E0F0" to="F0G0" fromLane="1" toLane="1" via=":F0_6_1" dir="s" state="m"/>
    <connection from="E1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_3_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" dir="s" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="1" via=":D1_4_1" dir="s" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="m"/>
    <connection from="E1E0" to="E0F0" fromLane="0" toLane="0" via=":E0_3_0" dir="l" state="M"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_4_0" dir="r" state="m"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" dir="l" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_1_1" dir="s" state="M"/>
    <connection from="E1E2" to="E2F2" fromLane="1" toLane="0" via=":E2_3_0" dir="r" state="m"/>
    <connection from="E1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_11_0" dir="l" state="m"/>
    <connection from="E1F1" to="F1G1" fromLane="0" toLane="0" via=":F1_12_0" dir="L" state="m"/>
    <connection from="E1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_13_0" dir="s" state="m"/>
    <connection from="E1F1" to="F1F0" fromLane="1" toLane="1" via=":F1_13_1" dir="s" state="m"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_3_0" dir="l" state="M"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" dir="s" state="M"/>
    <connection from="E2D2" to="D2D3" fromLane="1" toLane="0" via=":D2_5_0" dir="r" state="m"/>
    <connection from="E2E1" to="E1F1" fromLane="0" toLane="0" via=":E1_7_0" dir="L" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_8_0" dir="s" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_8_1" dir="s" state="M"/>
    <connection from="E2E1" to="E1D1" fromLane="1" toLane="0" via=":E1_10_0" dir="r" state="m"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_10_0" dir="l" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_11_0" dir="s" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_11_1" dir="s" state="M"/>
    <connection from="E2E3" to="E3F3" fromLane="1" toLane="0" via=":E3_13_0" dir="r" state="m"/>
    <connection from="E2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_9_0" dir="l" state="m"/>
    <connection from="E2F2" to="F2G2" fromLane="0" toLane="0" via=":F2_10_0" dir="s" state="m"/>
    <connection from="E2F2" to="F2G2" fromLane="0" toLane="1" via=":F2_10_1" dir="s" state="m"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="1" via=":F2_12_0" dir="r" state="m"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_0_0" dir="l" state="M"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="0" via=":D3_1_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3D4" fromLane="1" toLane="0" via=":D3_2_0" dir="r" state="M"/>
    <connection from="E3E2" to="E2F2" fromLane="0" toLane="0" via=":E2_8_0" dir="l" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="1" via=":E2_9_0" dir="s" state="M"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="1" via=":E2_10_0" dir="r" state="m"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_12_0" dir="l" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_13_0" dir="s" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_13_1" dir="s" state="M"/>
    <connection from="E3E4" to="E4F4" fromLane="1" toLane="1" via=":E4_15_0" dir="r" state="m"/>
    <connection from="E3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_7_0" dir="l" state="m"/>
    <connection from="E3F3" to="F3G3" fromLane="0" toLane="0" via=":F3_8_0" dir="s" state="m"/>
    <connection from="E3F3" to="F3G3" fromLane="0" toLane="1" via=":F3_8_1" dir="s" state="m"/>
    <connection from="E3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_10_0" dir="r" state="m"/>
    <connection from="E4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_4_0" dir="l" state="M"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" dir="s" state="M"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_1" dir="s" state="M"/>
    <connection from="E4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_7_0" dir="r" state="m"/>
    <connection from="E4E3" to="E3F3" fromLane="0" toLane="0" via=":E3_4_0" dir="l" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_5_0" dir="s" state="M"/>
    <connection from="E4E3" to="E3D3" fromLane="1" toLane="1" via=":E3_6_0" dir="r" state="m"/>
    <connection from="E4E5" to="E5D5" fromLane="0" toLane="0" via=":E5_10_0" dir="l" state="M"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_11_0" dir="s" state="M"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_11_1" dir="s" state="M"/>
    <connection from="E4E5" to="E5F5" fromLane="1" toLane="0" via=":E5_13_0" dir="r" state="m"/>
    <connection from="E4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_7_0" dir="l" state="M"/>
    <connection from="E4F4" to="F4G4" fromLane="0" toLane="0" via=":F4_8_0" dir="s" state="M"/>
    <connection from="E4F4" to="F4F3" fromLane="1" toLane="1" via=":F4_9_0" dir="r" state="m"/>
    <connection from="E5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_3_0" dir="l" state="m"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="0" via=":D5_4_0" dir="s" state="m"/>
    <connection from="E5D5" to="D5D6" fromLane="1" toLane="0" via=":D5_5_0" dir="r" state="m"/>
    <connection from="E5E4" to="E4F4" fromLane="0" toLane="0" via=":E4_4_0" dir="l" state="M"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_5_0" dir="s" state="M"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_5_1" dir="s" state="M"/>
    <connection from="E5E4" to="E4D4" fromLane="1" toLane="1" via=":E4_7_0" dir="r" state="m"/>
    <connection from="E5E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" dir="l" state="m"/>
    <connection from="E5E6" to="E6E7" fromLane="1" toLane="0" via=":E6_1_0" dir="s" state="m"/>
    <connection from="E5E6" to="E6F6" fromLane="1" toLane="0" via=":E6_2_0" dir="r" state="m"/>
    <connection from="E5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_7_0" dir="l" state="M"/>
    <connection from="E5F5" to="F5G5" fromLane="0" toLane="0" via=":F5_8_0" dir="s" state="m"/>
    <connection from="E5F5" to="F5F4" fromLane="0" toLane="1" via=":F5_9_0" dir="r" state="m"/>
    <connection from="E6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_4_0" dir="l" state="M"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_5_0" dir="s" state="M"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_5_1" dir="s" state="M"/>
    <connection from="E6D6" to="D6D7" fromLane="1" toLane="1" via=":D6_7_0" dir="r" state="M"/>
    <connection from="E6E5" to="E5F5" fromLane="0" toLane="0" via=":E5_4_0" dir="l" state="M"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="1" via=":E5_5_0" dir="s" state="M"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="1" via=":E5_6_0" dir="r" state="m"/>
    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0" via=":E7_9_0" dir="l" state="m"/>
    <connection from="E6E7" to="E7E8" fromLane="0" toLane="1" via=":E7_10_0" dir="s" state="m"/>
    <connection from="E6E7" to="E7F7" fromLane="0" toLane="0" via=":E7_11_0" dir="r" state="m"/>
    <connection from="E6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_12_0" dir="l" state="m"/>
    <connection from="E6F6" to="F6G6" fromLane="0" toLane="0" via=":F6_13_0" dir="s" state="m"/>
    <connection from="E6F6" to="F6F5" fromLane="0" toLane="1" via=":F6_14_0" dir="r" state="m"/>
    <connection from="E7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_0_0" dir="l" state="M"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_1_0" dir="s" state="m"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="1" via=":D7_1_1" dir="s" state="m"/>
    <connection from="E7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_3_0" dir="r" state="m"/>
    <connection from="E7E6" to="E6F6" fromLane="0" toLane="0" via=":E6_7_0" dir="l" state="m"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_8_0" dir="s" state="m"/>
    <connection from="E7E6" to="E6D6" fromLane="0" toLane="1" via=":E6_9_0" dir="r" state="m"/>
    <connection from="E7E8" to="E8D8" fromLane="0" toLane="0" via=":E8_0_0" dir="l" state="M"/>
    <connection from="E7E8" to="E8D8" fromLane="1" toLane="1" via=":E8_0_1" dir="l" state="M"/>
    <connection from="E7E8" to="E8F8" fromLane="1" toLane="0" via=":E8_2_0" dir="r" state="M"/>
    <connection from="E7F7" to="F7F8" fromLane="0" toLane="0" via=":F7_6_0" dir="l" state="m"/>
    <connection from="E7F7" to="F7G7" fromLane="0" toLane="0" via=":F7_7_0" dir="L" state="m"/>
    <connection from="E7F7" to="F7F6" fromLane="0" toLane="1" via=":F7_8_0" dir="r" state="m"/>
    <connection from="E8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_0_0" dir="l" state="M"/>
    <connection from="E8D8" to="D8C8" fromLane="1" toLane="0" via=":D8_1_0" dir="L" state="M"/>
    <connection from="E8E7" to="E7F7" fromLane="0" toLane="0" via=":E7_3_0" dir="s" state="M"/>
    <connection from="E8E7" to="E7E6" fromLane="0" toLane="0" via=":E7_4_0" dir="R" state="m"/>
    <connection from="E8E7" to="E7D7" fromLane="0" toLane="0" via=":E7_5_0" dir="r" state="m"/>
    <connection from="E8F8" to="F8G8" fromLane="0" toLane="0" via=":F8_6_0" dir="s" state="m"/>
    <connection from="E8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_7_0" dir="r" state="m"/>
    <connection from="F0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" dir="s" state="M"/>
    <connection from="F0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_1" dir="s" state="M"/>
    <connection from="F0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_2_0" dir="r" state="M"/>
    <connection from="F0F1" to="F1E1" fromLane="0" toLane="0" via=":F1_0_0" dir="L" state="M"/>
    <connection from="F0F1" to="F1F2" fromLane="0" toLane="0" via=":F1_1_0" dir="s" state="M"/>
    <connection from="F0F1" to="F1F2" fromLane="1" toLane="1" via=":F1_1_1" dir="s" state="M"/>
    <connection from="F0F1" to="F1G1" fromLane="1" toLane="0" via=":F1_3_0" dir="r" state="m"/>
    <connection from="F0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_4_0" dir="l" state="M"/>
    <connection from="F0G0" to="G0H0" fromLane="0" toLane="0" via=":G0_5_0" dir="s" state="M"/>
    <connection from="F0G0" to="G0H0" fromLane="1" toLane="1" via=":G0_5_1" dir="s" state="M"/>
    <connection from="F1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_4_0" dir="l" state="m"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" dir="L" state="m"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="1" via=":E1_6_0" dir="s" state="m"/>
    <connection from="F1F0" to="F0G0" fromLane="0" toLane="0" via=":F0_3_0" dir="l" state="M"/>
    <connection from="F1F0" to="F0E0" fromLane="1" toLane="1" via=":F0_4_0" dir="r" state="M"/>
    <connection from="F1F2" to="F2E2" fromLane="0" toLane="0" via=":F2_0_0" dir="l" state="M"/>
    <connection from="F1F2" to="F2F3" fromLane="0" toLane="0" via=":F2_1_0" dir="s" state="M"/>
    <connection from="F1F2" to="F2G2" fromLane="1" toLane="1" via=":F2_2_0" dir="r" state="m"/>
    <connection from="F1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_6_0" dir="l" state="M"/>
    <connection from="F1G1" to="G1H1" fromLane="0" toLane="1" via=":G1_7_0" dir="s" state="M"/>
    <connection from="F1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_8_0" dir="r" state="m"/>
    <connection from="F2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_4_0" dir="l" state="M"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" dir="s" state="m"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="1" via=":E2_5_1" dir="s" state="m"/>
    <connection from="F2E2" to="E2E3" fromLane="0" toLane="1" via=":E2_7_0" dir="r" state="m"/>
    <connection from="F2F1" to="F1G1" fromLane="0" toLane="0" via=":F1_7_0" dir="l" state="M"/>
    <connection from="F2F1" to="F1F0" fromLane="0" toLane="0" via=":F1_8_0" dir="s" state="M"/>
    <connection from="F2F1" to="F1F0" fromLane="1" toLane="1" via=":F1_8_1" dir="s" state="M"/>
    <connection from="F2F1" to="F1E1" fromLane="1" toLane="0" via=":F1_10_0" dir="r" state="m"/>
    <connection from="F2F3" to="F3E3" fromLane="0" toLane="0" via=":F3_11_0" dir="l" state="m"/>
    <connection from="F2F3" to="F3F4" fromLane="0" toLane="0" via=":F3_12_0" dir="s" state="m"/>
    <connection from="F2F3" to="F3G3" fromLane="0" toLane="1" via=":F3_13_0" dir="r" state="m"/>
    <connection from="F2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_9_0" dir="l" state="M"/>
    <connection from="F2G2" to="G2H2" fromLane="0" toLane="0" via=":G2_10_0" dir="s" state="M"/>
    <connection from="F2G2" to="G2G1" fromLane="1" toLane="0" via=":G2_11_0" dir="r" state="m"/>
    <connection from="F3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_0_0" dir="l" state="m"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_1_0" dir="s" state="m"/>
    <connection from="F3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_1_1" dir="s" state="m"/>
    <connection from="F3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_3_0" dir="r" state="m"/>
    <connection from="F3F2" to="F2G2" fromLane="0" toLane="0" via=":F2_6_0" dir="l" state="M"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="1" via=":F2_7_0" dir="s" state="M"/>
    <connection from="F3F2" to="F2E2" fromLane="0" toLane="0" via=":F2_8_0" dir="r" state="m"/>
    <connection from="F3F4" to="F4E4" fromLane="0" toLane="0" via=":F4_10_0" dir="l" state="m"/>
    <connection from="F3F4" to="F4F5" fromLane="0" toLane="0" via=":F4_11_0" dir="s" state="m"/>
    <connection from="F3F4" to="F4G4" fromLane="0" toLane="0" via=":F4_12_0" dir="r" state="m"/>
    <connection from="F3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_10_0" dir="l" state="M"/>
    <connection from="F3G3" to="G3H3" fromLane="0" toLane="0" via=":G3_11_0" dir="s" state="M"/>
    <connection from="F3G3" to="G3H3" fromLane="1" toLane="1" via=":G3_11_1" dir="s" state="M"/>
    <connection from="F3G3" to="G3G2" fromLane="1" toLane="0" via=":G3_13_0" dir="r" state="m"/>
    <connection from="F4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_0_0" dir="l" state="m"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_1_0" dir="s" state="m"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="1" via=":E4_1_1" dir="s" state="m"/>
    <connection from="F4E4" to="E4E5" fromLane="0" toLane="1" via=":E4_3_0" dir="r" state="m"/>
    <connection from="F4F3" to="F3G3" fromLane="0" toLane="0" via=":F3_4_0" dir="l" state="M"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_5_0" dir="s" state="m"/>
    <connection from="F4F3" to="F3E3" fromLane="1" toLane="1" via=":F3_6_0" dir="r" state="m"/>
    <connection from="F4F5" to="F5E5" fromLane="0" toLane="0" via=":F5_10_0" dir="l" state="M"/>
    <connection from="F4F5" to="F5F6" fromLane="0" toLane="1" via=":F5_11_0" dir="s" state="M"/>
    <connection from="F4F5" to="F5G5" fromLane="0" toLane="0" via=":F5_12_0" dir="r" state="m"/>
    <connection from="F4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_7_0" dir="l" state="m"/>
    <connection from="F4G4" to="G4H4" fromLane="0" toLane="0" via=":G4_8_0" dir="s" state="m"/>
    <connection from="F4G4" to="G4H4" fromLane="0" toLane="1" via=":G4_8_1" dir="s" state="m"/>
    <connection from="F4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_10_0" dir="r" state="m"/>
    <connection from="F5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_0_0" dir="l" state="M"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_1_0" dir="s" state="m"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="1" via=":E5_1_1" dir="s" state="m"/>
    <connection from="F5E5" to="E5E6" fromLane="0" toLane="1" via=":E5_3_0" dir="r" state="m"/>
    <connection from="F5F4" to="F4G4" fromLane="0" toLane="0" via=":F4_3_0" dir="l" state="m"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_4_0" dir="s" state="m"/>
    <connection from="F5F4" to="F4F3" fromLane="1" toLane="1" via=":F4_4_1" dir="s" state="m"/>
    <connection from="F5F4" to="F4E4" fromLane="1" toLane="0" via=":F4_6_0" dir="r" state="m"/>
    <connection from="F5F6" to="F6E6" fromLane="0" toLane="0" via=":F6_0_0" dir="l" state="M"/>
    <connection from="F5F6" to="F6F7" fromLane="0" toLane="0" via=":F6_1_0" dir="s" state="M"/>
    <connection from="F5F6" to="F6F7" fromLane="1" toLane="1" via=":F6_1_1" dir="s" state="M"/>
    <connection from="F5F6" to="F6G6" fromLane="1" toLane="0" via=":F6_3_0" dir="r" state="m"/>
    <connection from="F5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_9_0" dir="l" state="m"/>
    <connection from="F5G5" to="G5H5" fromLane="0" toLane="0" via=":G5_10_0" dir="s" state="m"/>
    <connection from="F5G5" to="G5H5" fromLane="0" toLane="1" via=":G5_10_1" dir="s" state="m"/>
    <connection from="F5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_12_0" dir="r" state="m"/>
    <connection from="F6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_3_0" dir="l" state="M"/>
    <connection from="F6E6" to="E6D6" fromLane="0" toLane="0" via=":E6_4_0" dir="s" state="M"/>
    <connection from="F6E6" to="E6D6" fromLane="1" toLane="1" via=":E6_4_1" dir="s" state="M"/>
    <connection from="F6E6" to="E6E7" fromLane="1" toLane="0" via=":E6_6_0" dir="r" state="m"/>
    <connection from="F6F5" to="F5G5" fromLane="0" toLane="0" via=":F5_3_0" dir="l" state="M"/>
    <connection from="F6F5" to="F5F4" fromLane="0" toLane="0" via=":F5_4_0" dir="s" state="M"/>
    <connection from="F6F5" to="F5F4" fromLane="1" toLane="1" via=":F5_4_1" dir="s" state="M"/>
    <connection from="F6F5" to="F5E5" fromLane="1" toLane="0" via=":F5_6_0" dir="r" state="m"/>
    <connection from="F6F7" to="F7E7" fromLane="0" toLane="0" via=":F7_9_0" dir="l" state="M"/>
    <connection from="F6F7" to="F7F8" fromLane="0" toLane="0" via=":F7_10_0" dir="s" state="M"/>
    <connection from="F6F7" to="F7F8" fromLane="1" toLane="1" via=":F7_10_1" dir="s" state="M"/>
    <connection from="F6F7" to="F7G7" fromLane="1" toLane="0" via=":F7_12_0" dir="r" state="m"/>
    <connection from="F6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_8_0" dir="l" state="m"/>
    <connection from="F6G6" to="G6H6" fromLane="0" toLane="0" via=":G6_9_0" dir="s" state="m"/>
    <connection from="F6G6" to="G6G5" fromLane="0" toLane="1" via=":G6_10_0" dir="r" state="m"/>
    <connection from="F7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_0_0" dir="l" state="M"/>
    <connection from="F7E7" to="E7D7" fromLane="0" toLane="0" via=":E7_1_0" dir="L" state="M"/>
    <connection from="F7E7" to="E7E8" fromLane="0" toLane="1" via=":E7_2_0" dir="s" state="M"/>
    <connection from="F7F6" to="F6G6" fromLane="0" toLane="0" via=":F6_8_0" dir="l" state="M"/>
    <connection from="F7F6" to="F6F5" fromLane="0" toLane="0" via=":F6_9_0" dir="s" state="M"/>
    <connection from="F7F6" to="F6F5" fromLane="1" toLane="1" via=":F6_9_1" dir="s" state="M"/>
    <connection from="F7F6" to="F6E6" fromLane="1" toLane="1" via=":F6_11_0" dir="r" state="m"/>
    <connection from="F7F8" to="F8E8" fromLane="0" toLane="0" via=":F8_0_0" dir="l" state="M"/>
    <connection from="F7F8" to="F8E8" fromLane="1" toLane="1" via=":F8_0_1" dir="l" state="M"/>
    <connection from="F7F8" to="F8G8" fromLane="1" toLane="0" via=":F8_2_0" dir="r" state="M"/>
    <connection from="F7G7" to="G7G8" fromLane="0" toLane="0" via=":G7_10_0" dir="l" state="m"/>
    <connection from="F7G7" to="G7H7" fromLane="0" toLane="0" via=":G7_11_0" dir="s" state="m"/>
    <connection from="F7G7" to="G7H7" fromLane="0" toLane="1" via=":G7_11_1" dir="s" state="m"/>
    <connection from="F7G7" to="G7G6" fromLane="0" toLane="1" via=":G7_13_0" dir="r" state="m"/>
    <connection from="F8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_3_0" dir="l" state="M"/>
    <connection from="F8E8" to="E8D8" fromLane="0" toLane="0" via=":E8_4_0" dir="s" state="m"/>
    <connection from="F8E8" to="E8D8" fromLane="1" toLane="1" via=":E8_4_1" dir="s" state="m"/>
    <connection from="F8F7" to="F7G7" fromLane="0" toLane="0" via=":F7_3_0" dir="l" state="M"/>
    <connection from="F8F7" to="F7F6" fromLane="0" toLane="1" via=":F7_4_0" dir="s" state="M"/>
    <connection from="F8F7" to="F7E7" fromLane="0" toLane="0" via=":F7_5_0" dir="r" state="m"/>
    <connection from="F8G8" to="G8H8" fromLane="0" toLane="0" via=":G8_3_0" dir="s" state="M"/>
    <connection from="F8G8" to="G8G7" fromLane="0" toLane="1" via=":G8_4_0" dir="r" state="m"/>
    <connection from="G0F0" to="F0E0" fromLane="0" toLane="0" via=":F0_0_0" dir="s" state="m"/>
    <connection from="G0F0" to="F0E0" fromLane="0" toLane="1" via=":F0_0_1" dir="s" state="m"/>
    <connection from="G0F0" to="F0F1" fromLane="0" toLane="1" via=":F0_2_0" dir="r" state="m"/>
    <connection from="G0G1" to="G1F1" fromLane="0" toLane="0" via=":G1_9_0" dir="l" state="M"/>
    <connection from="G0G1" to="G1G2" fromLane="0" toLane="0" via=":G1_10_0" dir="s" state="m"/>
    <connection from="G0G1" to="G1H1" fromLane="0" toLane="1" via=":G1_11_0" dir="r" state="m"/>
    <connection from="G0H0" to="H0H1" fromLane="0" toLane="0" via=":H0_6_0" dir="l" state="M"/>
    <connection from="G0H0" to="H0I0" fromLane="0" toLane="0" via=":H0_7_0" dir="s" state="m"/>
    <connection from="G0H0" to="H0I0" fromLane="1" toLane="1" via=":H0_7_1" dir="s" state="m"/>
    <connection from="G1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_4_0" dir="l" state="m"/>
    <connection from="G1F1" to="F1E1" fromLane="0" toLane="0" via=":F1_5_0" dir="R" state="m"/>
    <connection from="G1F1" to="F1F2" fromLane="1" toLane="1" via=":F1_6_0" dir="r" state="m"/>
    <connection from="G1G0" to="G0H0" fromLane="0" toLane="0" via=":G0_2_0" dir="l" state="m"/>
    <connection from="G1G0" to="G0F0" fromLane="0" toLane="0" via=":G0_3_0" dir="r" state="m"/>
    <connection from="G1G2" to="G2F2" fromLane="0" toLane="0" via=":G2_0_0" dir="l" state="m"/>
    <connection from="G1G2" to="G2G3" fromLane="0" toLane="0" via=":G2_1_0" dir="s" state="m"/>
    <connection from="G1G2" to="G2H2" fromLane="0" toLane="0" via=":G2_2_0" dir="r" state="m"/>
    <connection from="G1H1" to="H1H2" fromLane="0" toLane="0" via=":H1_11_0" dir="l" state="M"/>
    <connection from="G1H1" to="H1I1" fromLane="0" toLane="0" via=":H1_12_0" dir="s" state="M"/>
    <connection from="G1H1" to="H1H0" fromLane="1" toLane="1" via=":H1_13_0" dir="r" state="m"/>
    <connection from="G2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_3_0" dir="l" state="M"/>
    <connection from="G2F2" to="F2E2" fromLane="0" toLane="0" via=":F2_4_0" dir="s" state="m"/>
    <connection from="G2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_5_0" dir="r" state="m"/>
    <connection from="G2G1" to="G1H1" fromLane="0" toLane="0" via=":G1_3_0" dir="l" state="M"/>
    <connection from="G2G1" to="G1G0" fromLane="0" toLane="0" via=":G1_4_0" dir="s" state="m"/>
    <connection from="G2G1" to="G1F1" fromLane="0" toLane="1" via=":G1_5_0" dir="r" state="m"/>
    <connection from="G2G3" to="G3F3" fromLane="0" toLane="0" via=":G3_0_0" dir="l" state="M"/>
    <connection from="G2G3" to="G3G4" fromLane="0" toLane="0" via=":G3_1_0" dir="s" state="m"/>
    <connection from="G2G3" to="G3G4" fromLane="0" toLane="1" via=":G3_1_1" dir="s" state="m"/>
    <connection from="G2G3" to="G3H3" fromLane="0" toLane="1" via=":G3_3_0" dir="r" state="m"/>
    <connection from="G2H2" to="H2H3" fromLane="0" toLane="0" via=":H2_7_0" dir="l" state="m"/>
    <connection from="G2H2" to="H2I2" fromLane="0" toLane="0" via=":H2_8_0" dir="s" state="m"/>
    <connection from="G2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_9_0" dir="r" state="m"/>
    <connection from="G3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_0_0" dir="l" state="M"/>
    <connection from="G3F3" to="F3E3" fromLane="0" toLane="0" via=":F3_1_0" dir="s" state="M"/>
    <connection from="G3F3" to="F3E3" fromLane="1" toLane="1" via=":F3_1_1" dir="s" state="M"/>
    <connection from="G3F3" to="F3F4" fromLane="1" toLane="0" via=":F3_3_0" dir="r" state="M"/>
    <connection from="G3G2" to="G2H2" fromLane="0" toLane="0" via=":G2_6_0" dir="l" state="m"/>
    <connection from="G3G2" to="G2G1" fromLane="0" toLane="0" via=":G2_7_0" dir="s" state="m"/>
    <connection from="G3G2" to="G2F2" fromLane="0" toLane="0" via=":G2_8_0" dir="r" state="m"/>
    <connection from="G3G4" to="G4F4" fromLane="0" toLane="0" via=":G4_11_0" dir="l" state="M"/>
    <connection from="G3G4" to="G4G5" fromLane="0" toLane="0" via=":G4_12_0" dir="s" state="M"/>
    <connection from="G3G4" to="G4H4" fromLane="1" toLane="1" via=":G4_13_0" dir="r" state="M"/>
    <connection from="G3H3" to="H3H4" fromLane="0" toLane="0" via=":H3_9_0" dir="l" state="M"/>
    <connection from="G3H3" to="H3I3" fromLane="0" toLane="0" via=":H3_10_0" dir="s" state="M"/>
    <connection from="G3H3" to="H3I3" fromLane="1" toLane="1" via=":H3_10_1" dir="s" state="M"/>
    <connection from="G3H3" to="H3H2" fromLane="1" toLane="0" via=":H3_12_0" dir="r" state="m"/>
    <connection from="G4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_0_0" dir="l" state="M"/>
    <connection from="G4F4" to="F4E4" fromLane="1" toLane="0" via=":F4_1_0" dir="s" state="M"/>
    <connection from="G4F4" to="F4F5" fromLane="1" toLane="0" via=":F4_2_0" dir="r" state="m"/>
    <connection from="G4G3" to="G3H3" fromLane="0" toLane="0" via=":G3_7_0" dir="l" state="m"/>
    <connection from="G4G3" to="G3G2" fromLane="0" toLane="0" via=":G3_8_0" dir="s" state="m"/>
    <connection from="G4G3" to="G3F3" fromLane="0" toLane="1" via=":G3_9_0" dir="r" state="m"/>
    <connection from="G4G5" to="G5F5" fromLane="0" toLane="0" via=":G5_0_0" dir="l" state="m"/>
    <connection from="G4G5" to="G5G6" fromLane="0" toLane="0" via=":G5_1_0" dir="s" state="m"/>
    <connection from="G4G5" to="G5H5" fromLane="0" toLane="1" via=":G5_2_0" dir="r" state="m"/>
    <connection from="G4H4" to="H4H5" fromLane="0" toLane="0" via=":H4_6_0" dir="l" state="M"/>
    <connection from="G4H4" to="H4I4" fromLane="0" toLane="0" via=":H4_7_0" dir="L" state="m"/>
    <connection from="G4H4" to="H4I4" fromLane="1" toLane="1" via=":H4_7_1" dir="L" state="m"/>
    <connection from="G4H4" to="H4H3" fromLane="1" toLane="0" via=":H4_9_0" dir="r" state="m"/>
    <connection from="G5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_0_0" dir="l" state="m"/>
    <connection from="G5F5" to="F5E5" fromLane="0" toLane="0" via=":F5_1_0" dir="s" state="m"/>
    <connection from="G5F5" to="F5F6" fromLane="0" toLane="1" via=":F5_2_0" dir="r" state="m"/>
    <connection from="G5G4" to="G4H4" fromLane="0" toLane="0" via=":G4_4_0" dir="l" state="M"/>
    <connection from="G5G4" to="G4G3" fromLane="0" toLane="0" via=":G4_5_0" dir="s" state="m"/>
    <connection from="G5G4" to="G4F4" fromLane="0" toLane="1" via=":G4_6_0" dir="r" state="m"/>
    <connection from="G5G6" to="G6F6" fromLane="0" toLane="0" via=":G6_11_0" dir="l" state="m"/>
    <connection from="G5G6" to="G6G7" fromLane="0" toLane="0" via=":G6_12_0" dir="L" state="m"/>
    <connection from="G5G6" to="G6H6" fromLane="0" toLane="0" via=":G6_13_0" dir="r" state="m"/>
    <connection from="G5H5" to="H5H6" fromLane="0" toLane="0" via=":H5_11_0" dir="l" state="M"/>
    <connection from="G5H5" to="H5I5" fromLane="0" toLane="0" via=":H5_12_0" dir="s" state="M"/>
    <connection from="G5H5" to="H5H4" fromLane="1" toLane="1" via=":H5_13_0" dir="r" state="M"/>
    <connection from="G6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_4_0" dir="l" state="m"/>
    <connection from="G6F6" to="F6E6" fromLane="0" toLane="0" via=":F6_5_0" dir="s" state="m"/>
    <connection from="G6F6" to="F6E6" fromLane="1" toLane="1" via=":F6_5_1" dir="s" state="m"/>
    <connection from="G6F6" to="F6F7" fromLane="1" toLane="1" via=":F6_7_0" dir="r" state="m"/>
    <connection from="G6G5" to="G5H5" fromLane="0" toLane="0" via=":G5_6_0" dir="l" state="M"/>
    <connection from="G6G5" to="G5G4" fromLane="1" toLane="0" via=":G5_7_0" dir="s" state="m"/>
    <connection from="G6G5" to="G5F5" fromLane="1" toLane="0" via=":G5_8_0" dir="r" state="m"/>
    <connection from="G6G7" to="G7F7" fromLane="0" toLane="0" via=":G7_0_0" dir="l" state="m"/>
    <connection from="G6G7" to="G7G8" fromLane="0" toLane="0" via=":G7_1_0" dir="s" state="m"/>
    <connection from="G6G7" to="G7H7" fromLane="0" toLane="1" via=":G7_2_0" dir="r" state="m"/>
    <connection from="G6H6" to="H6H7" fromLane="0" toLane="0" via=":H6_9_0" dir="l" state="M"/>
    <connection from="G6H6" to="H6I6" fromLane="0" toLane="0" via=":H6_10_0" dir="s" state="M"/>
    <connection from="G6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_11_0" dir="r" state="m"/>
    <connection from="G7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_0_0" dir="l" state="M"/>
    <connection from="G7F7" to="F7E7" fromLane="0" toLane="0" via=":F7_1_0" dir="R" state="m"/>
    <connection from="G7F7" to="F7F8" fromLane="0" toLane="1" via=":F7_2_0" dir="r" state="m"/>
    <connection from="G7G6" to="G6H6" fromLane="0" toLane="0" via=":G6_4_0" dir="l" state="M"/>
    <connection from="G7G6" to="G6G5" fromLane="0" toLane="0" via=":G6_5_0" dir="R" state="m"/>
    <connection from="G7G6" to="G6G5" fromLane="1" toLane="1" via=":G6_5_1" dir="R" state="m"/>
    <connection from="G7G6" to="G6F6" fromLane="1" toLane="1" via=":G6_7_0" dir="r" state="m"/>
    <connection from="G7G8" to="G8F8" fromLane="0" toLane="0" via=":G8_5_0" dir="l" state="m"/>
    <connection from="G7G8" to="G8H8" fromLane="0" toLane="0" via=":G8_6_0" dir="r" state="m"/>
    <connection from="G7H7" to="H7H8" fromLane="0" toLane="0" via=":H7_9_0" dir="l" state="M"/>
    <connection from="G7H7" to="H7I7" fromLane="0" toLane="0" via=":H7_10_0" dir="s" state="M"/>
    <connection from="G7H7" to="H7H6" fromLane="1" toLane="0" via=":H7_11_0" dir="r" state="m"/>
    <connection from="G8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_3_0" dir="l" state="M"/>
    <connection from="G8F8" to="F8E8" fromLane="0" toLane="0" via=":F8_4_0" dir="s" state="m"/>
    <connection from="G8F8" to="F8E8" fromLane="0" toLane="1" via=":F8_4_1" dir="s" state="m"/>
    <connection from="G8G7" to="G7H7" fromLane="0" toLane="0" via=":G7_6_0" dir="l" state="M"/>
    <connection from="G8G7" to="G7G6" fromLane="0" toLane="0" via=":G7_7_0" dir="s" state="m"/>
    <connection from="G8G7" to="G7G6" fromLane="1" toLane="1" via=":G7_7_1" dir="s" state="m"/>
    <connection from="G8G7" to="G7F7" fromLane="1" toLane="0" via=":G7_9_0" dir="r" state="m"/>
    <connection from="G8H8" to="H8I8" fromLane="0" toLane="0" via=":H8_3_0" dir="s" state="M"/>
    <connection from="G8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_4_0" dir="r" state="m"/>
    <connection from="H0G0" to="G0F0" fromLane="0" toLane="0" via=":G0_0_0" dir="s" state="M"/>
    <connection from="H0G0" to="G0G1" fromLane="1" toLane="0" via=":G0_1_0" dir="r" state="m"/>
    <connection from="H0H1" to="H1G1" fromLane="0" toLane="0" via=":H1_0_0" dir="l" state="m"/>
    <connection from="H0H1" to="H1H2" fromLane="0" toLane="0" via=":H1_1_0" dir="s" state="m"/>
    <connection from="H0H1" to="H1H2" fromLane="1" toLane="1" via=":H1_1_1" dir="s" state="m"/>
    <connection from="H0H1" to="H1I1" fromLane="1" toLane="0" via=":H1_3_0" dir="r" state="m"/>
    <connection from="H0I0" to="I0I1" fromLane="0" toLane="0" via=":I0_4_0" dir="l" state="M"/>
    <connection from="H0I0" to="I0I1" fromLane="1" toLane="1" via=":I0_4_1" dir="l" state="M"/>
    <connection from="H0I0" to="I0J0" fromLane="1" toLane="0" via=":I0_6_0" dir="s" state="M"/>
    <connection from="H1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_0_0" dir="l" state="M"/>
    <connection from="H1G1" to="G1F1" fromLane="0" toLane="1" via=":G1_1_0" dir="s" state="M"/>
    <connection from="H1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_2_0" dir="r" state="m"/>
    <connection from="H1H0" to="H0I0" fromLane="0" toLane="0" via=":H0_3_0" dir="l" state="M"/>
    <connection from="H1H0" to="H0I0" fromLane="1" toLane="1" via=":H0_3_1" dir="l" state="M"/>
    <connection from="H1H0" to="H0G0" fromLane="1" toLane="1" via=":H0_5_0" dir="r" state="M"/>
    <connection from="H1H2" to="H2G2" fromLane="0" toLane="0" via=":H2_10_0" dir="l" state="M"/>
    <connection from="H1H2" to="H2H3" fromLane="1" toLane="0" via=":H2_11_0" dir="s" state="M"/>
    <connection from="H1H2" to="H2I2" fromLane="1" toLane="0" via=":H2_12_0" dir="r" state="M"/>
    <connection from="H1I1" to="I1I2" fromLane="0" toLane="0" via=":I1_11_0" dir="l" state="m"/>
    <connection from="H1I1" to="I1J1" fromLane="0" toLane="0" via=":I1_12_0" dir="s" state="m"/>
    <connection from="H1I1" to="I1I0" fromLane="0" toLane="0" via=":I1_13_0" dir="r" state="m"/>
    <connection from="H2G2" to="G2G1" fromLane="0" toLane="0" via=":G2_3_0" dir="l" state="M"/>
    <connection from="H2G2" to="G2F2" fromLane="0" toLane="0" via=":G2_4_0" dir="s" state="M"/>
    <connection from="H2G2" to="G2G3" fromLane="1" toLane="0" via=":G2_5_0" dir="r" state="m"/>
    <connection from="H2H1" to="H1I1" fromLane="0" toLane="0" via=":H1_7_0" dir="l" state="m"/>
    <connection from="H2H1" to="H1H0" fromLane="0" toLane="0" via=":H1_8_0" dir="s" state="m"/>
    <connection from="H2H1" to="H1H0" fromLane="0" toLane="1" via=":H1_8_1" dir="s" state="m"/>
    <connection from="H2H1" to="H1G1" fromLane="0" toLane="0" via=":H1_10_0" dir="r" state="m"/>
    <connection from="H2H3" to="H3G3" fromLane="0" toLane="0" via=":H3_0_0" dir="l" state="m"/>
    <connection from="H2H3" to="H3H4" fromLane="0" toLane="0" via=":H3_1_0" dir="s" state="m"/>
    <connection from="H2H3" to="H3I3" fromLane="0" toLane="1" via=":H3_2_0" dir="r" state="m"/>
    <connection from="H2I2" to="I2I3" fromLane="0" toLane="0" via=":I2_7_0" dir="l" state="m"/>
    <connection from="H2I2" to="I2J2" fromLane="0" toLane="0" via=":I2_8_0" dir="s" state="m"/>
    <connection from="H2I2" to="I2J2" fromLane="0" toLane="1" via=":I2_8_1" dir="s" state="m"/>
    <connection from="H2I2" to="I2I1" fromLane="0" toLane="0" via=":I2_10_0" dir="r" state="m"/>
    <connection from="H3G3" to="G3G2" fromLane="0" toLane="0" via=":G3_4_0" dir="l" state="M"/>
    <connection from="H3G3" to="G3F3" fromLane="0" toLane="1" via=":G3_5_0" dir="s" state="M"/>
    <connection from="H3G3" to="G3G4" fromLane="0" toLane="1" via=":G3_6_0" dir="r" state="m"/>
    <connection from="H3H2" to="H2I2" fromLane="0" toLane="0" via=":H2_4_0" dir="l" state="m"/>
    <connection from="H3H2" to="H2H1" fromLane="0" toLane="0" via=":H2_5_0" dir="s" state="m"/>
    <connection from="H3H2" to="H2G2" fromLane="0" toLane="1" via=":H2_6_0" dir="r" state="m"/>
    <connection from="H3H4" to="H4G4" fromLane="0" toLane="0" via=":H4_10_0" dir="l" state="M"/>
    <connection from="H3H4" to="H4H5" fromLane="0" toLane="0" via=":H4_11_0" dir="s" state="m"/>
    <connection from="H3H4" to="H4H5" fromLane="0" toLane="1" via=":H4_11_1" dir="s" state="m"/>
    <connection from="H3H4" to="H4I4" fromLane="0" toLane="1" via=":H4_13_0" dir="r" state="m"/>
    <connection from="H3I3" to="I3I4" fromLane="0" toLane="0" via=":I3_11_0" dir="l" state="M"/>
    <connection from="H3I3" to="I3J3" fromLane="1" toLane="0" via=":I3_12_0" dir="R" state="M"/>
    <connection from="H3I3" to="I3I2" fromLane="1" toLane="0" via=":I3_13_0" dir="r" state="m"/>
    <connection from="H4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_0_0" dir="l" state="M"/>
    <connection from="H4G4" to="G4F4" fromLane="0" toLane="0" via=":G4_1_0" dir="s" state="m"/>
    <connection from="H4G4" to="G4F4" fromLane="1" toLane="1" via=":G4_1_1" dir="s" state="m"/>
    <connection from="H4G4" to="G4G5" fromLane="1" toLane="0" via=":G4_3_0" dir="r" state="m"/>
    <connection from="H4H3" to="H3I3" fromLane="0" toLane="0" via=":H3_6_0" dir="l" state="m"/>
    <connection from="H4H3" to="H3H2" fromLane="0" toLane="0" via=":H3_7_0" dir="s" state="m"/>
    <connection from="H4H3" to="H3G3" fromLane="0" toLane="0" via=":H3_8_0" dir="r" state="m"/>
    <connection from="H4H5" to="H5G5" fromLane="0" toLane="0" via=":H5_0_0" dir="l" state="M"/>
    <connection from="H4H5" to="H5H6" fromLane="1" toLane="0" via=":H5_1_0" dir="s" state="m"/>
    <connection from="H4H5" to="H5I5" fromLane="1" toLane="0" via=":H5_2_0" dir="r" state="m"/>
    <connection from="H4I4" to="I4I5" fromLane="0" toLane="0" via=":I4_6_0" dir="l" state="m"/>
    <connection from="H4I4" to="I4J4" fromLane="1" toLane="0" via=":I4_7_0" dir="R" state="m"/>
    <connection from="H4I4" to="I4I3" fromLane="1" toLane="0" via=":I4_8_0" dir="r" state="m"/>
    <connection from="H5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_3_0" dir="l" state="M"/>
    <connection from="H5G5" to="G5F5" fromLane="0" toLane="0" via=":G5_4_0" dir="s" state="M"/>
    <connection from="H5G5" to="G5G6" fromLane="1" toLane="0" via=":G5_5_0" dir="r" state="M"/>
    <connection from="H5H4" to="H4I4" fromLane="0" toLane="0" via=":H4_3_0" dir="l" state="M"/>
    <connection from="H5H4" to="H4H3" fromLane="1" toLane="0" via=":H4_4_0" dir="s" state="M"/>
    <connection from="H5H4" to="H4G4" fromLane="1" toLane="1" via=":H4_5_0" dir="r" state="M"/>
    <connection from="H5H6" to="H6G6" fromLane="0" toLane="0" via=":H6_0_0" dir="l" state="M"/>
    <connection from="H5H6" to="H6H7" fromLane="0" toLane="0" via=":H6_1_0" dir="s" state="m"/>
    <connection from="H5H6" to="H6I6" fromLane="0" toLane="0" via=":H6_2_0" dir="r" state="m"/>
    <connection from="H5I5" to="I5I6" fromLane="0" toLane="0" via=":I5_10_0" dir="l" state="m"/>
    <connection from="H5I5" to="I5J5" fromLane="0" toLane="0" via=":I5_11_0" dir="s" state="m"/>
    <connection from="H5I5" to="I5I4" fromLane="0" toLane="1" via=":I5_12_0" dir="r" state="m"/>
    <connection from="H6G6" to="G6G5" fromLane="0" toLane="0" via=":G6_0_0" dir="l" state="M"/>
    <connection from="H6G6" to="G6F6" fromLane="0" toLane="0" via=":G6_1_0" dir="s" state="M"/>
    <connection from="H6G6" to="G6F6" fromLane="1" toLane="1" via=":G6_1_1" dir="s" state="M"/>
    <connection from="H6G6" to="G6G7" fromLane="1" toLane="0" via=":G6_3_0" dir="r" state="M"/>
    <connection from="H6H5" to="H5I5" fromLane="0" toLane="0" via=":H5_7_0" dir="l" state="m"/>
    <connection from="H6H5" to="H5H4" fromLane="0" toLane="0" via=":H5_8_0" dir="s" state="m"/>
    <connection from="H6H5" to="H5H4" fromLane="0" toLane="1" via=":H5_8_1" dir="s" state="m"/>
    <connection from="H6H5" to="H5G5" fromLane="0" toLane="1" via=":H5_10_0" dir="r" state="m"/>
    <connection from="H6H7" to="H7G7" fromLane="0" toLane="0" via=":H7_0_0" dir="l" state="M"/>
    <connection from="H6H7" to="H7H8" fromLane="0" toLane="0" via=":H7_1_0" dir="s" state="m"/>
    <connection from="H6H7" to="H7I7" fromLane="0" toLane="0" via=":H7_2_0" dir="r" state="m"/>
    <connection from="H6I6" to="I6I7" fromLane="0" toLane="0" via=":I6_10_0" dir="l" state="m"/>
    <connection from="H6I6" to="I6J6" fromLane="0" toLane="0" via=":I6_11_0" dir="s" state="m"/>
    <connection from="H6I6" to="I6I5" fromLane="0" toLane="0" via=":I6_12_0" dir="r" state="m"/>
    <connection from="H7G7" to="G7G6" fromLane="0" toLane="0" via=":G7_3_0" dir="l" state="M"/>
    <connection from="H7G7" to="G7F7" fromLane="1" toLane="0" via=":G7_4_0" dir="s" state="M"/>
    <connection from="H7G7" to="G7G8" fromLane="1" toLane="0" via=":G7_5_0" dir="r" state="M"/>
    <connection from="H7H6" to="H6I6" fromLane="0" toLane="0" via=":H6_6_0" dir="l" state="m"/>
    <connection from="H7H6" to="H6H5" fromLane="0" toLane="0" via=":H6_7_0" dir="s" state="m"/>
    <connection from="H7H6" to="H6G6" fromLane="0" toLane="1" via=":H6_8_0" dir="r" state="m"/>
    <connection from="H7H8" to="H8G8" fromLane="0" toLane="0" via=":H8_5_0" dir="l" state="m"/>
    <connection from="H7H8" to="H8I8" fromLane="0" toLane="0" via=":H8_6_0" dir="r" state="m"/>
    <connection from="H7I7" to="I7I8" fromLane="0" toLane="0" via=":I7_6_0" dir="l" state="m"/>
    <connection from="H7I7" to="I7J7" fromLane="0" toLane="0" via=":I7_7_0" dir="s" state="m"/>
    <connection from="H7I7" to="I7I6" fromLane="0" toLane="0" via=":I7_8_0" dir="r" state="m"/>
    <connection from="H8G8" to="G8G7" fromLane="0" toLane="0" via=":G8_0_0" dir="l" state="M"/>
    <connection from="H8G8" to="G8G7" fromLane="1" toLane="1" via=":G8_0_1" dir="l" state="M"/>
    <connection from="H8G8" to="G8F8" fromLane="1" toLane="0" via=":G8_2_0" dir="s" state="M"/>
    <connection from="H8H7" to="H7I7" fromLane="0" toLane="0" via=":H7_6_0" dir="l" state="m"/>
    <connection from="H8H7" to="H7H6" fromLane="0" toLane="0" via=":H7_7_0" dir="s" state="m"/>
    <connection from="H8H7" to="H7G7" fromLane="0" toLane="1" via=":H7_8_0" dir="r" state="m"/>
    <connection from="H8I8" to="I8J8" fromLane="0" toLane="0" via=":I8_6_0" dir="s" state="m"/>
    <connection from="H8I8" to="I8J8" fromLane="0" toLane="1" via=":I8_6_1" dir="s" state="m"/>
    <connection from="H8I8" to="I8I7" fromLane="0" toLane="1" via=":I8_8_0" dir="r" state="m"/>
    <connection from="I0H0" to="H0G0" fromLane="0" toLane="0" via=":H0_0_0" dir="s" state="m"/>
    <connection from="I0H0" to="H0G0" fromLane="0" toLane="1" via=":H0_0_1" dir="s" state="m"/>
    <connection from="I0H0" to="H0H1" fromLane="0" toLane="1" via=":H0_2_0" dir="r" state="m"/>
    <connection from="I0I1" to="I1H1" fromLane="0" toLane="0" via=":I1_0_0" dir="l" state="M"/>
    <connection from="I0I1" to="I1I2" fromLane="0" toLane="0" via=":I1_1_0" dir="s" state="M"/>
    <connection from="I0I1" to="I1I2" fromLane="1" toLane="1" via=":I1_1_1" dir="s" state="M"/>
    <connection from="I0I1" to="I1J1" fromLane="1" toLane="0" via=":I1_3_0" dir="r" state="m"/>
    <connection from="I0J0" to="J0J1" fromLane="0" toLane="0" via=":J0_2_0" dir="l" state="M"/>
    <connection from="I1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_4_0" dir="l" state="M"/>
    <connection from="I1H1" to="H1G1" fromLane="0" toLane="0" via=":H1_5_0" dir="s" state="M"/>
    <connection from="I1H1" to="H1H2" fromLane="1" toLane="1" via=":H1_6_0" dir="r" state="m"/>
    <connection from="I1I0" to="I0J0" fromLane="0" toLane="0" via=":I0_2_0" dir="l" state="m"/>
    <connection from="I1I0" to="I0H0" fromLane="0" toLane="0" via=":I0_3_0" dir="r" state="m"/>
    <connection from="I1I2" to="I2H2" fromLane="0" toLane="0" via=":I2_11_0" dir="l" state="M"/>
    <connection from="I1I2" to="I2I3" fromLane="0" toLane="0" via=":I2_12_0" dir="s" state="M"/>
    <connection from="I1I2" to="I2J2" fromLane="1" toLane="1" via=":I2_13_0" dir="r" state="M"/>
    <connection from="I1J1" to="J1J2" fromLane="0" toLane="0" via=":J1_3_0" dir="l" state="M"/>
    <connection from="I1J1" to="J1J0" fromLane="0" toLane="1" via=":J1_4_0" dir="r" state="m"/>
    <connection from="I2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_0_0" dir="l" state="M"/>
    <connection from="I2H2" to="H2G2" fromLane="0" toLane="0" via=":H2_1_0" dir="s" state="m"/>
    <connection from="I2H2" to="H2G2" fromLane="1" toLane="1" via=":H2_1_1" dir="s" state="m"/>
    <connection from="I2H2" to="H2H3" fromLane="1" toLane="0" via=":H2_3_0" dir="r" state="m"/>
    <connection from="I2I1" to="I1J1" fromLane="0" toLane="0" via=":I1_8_0" dir="l" state="M"/>
    <connection from="I2I1" to="I1I0" fromLane="0" toLane="0" via=":I1_9_0" dir="s" state="M"/>
    <connection from="I2I1" to="I1H1" fromLane="0" toLane="1" via=":I1_10_0" dir="r" state="m"/>
    <connection from="I2I3" to="I3H3" fromLane="0" toLane="0" via=":I3_0_0" dir="l" state="m"/>
    <connection from="I2I3" to="I3I4" fromLane="0" toLane="0" via=":I3_1_0" dir="s" state="m"/>
    <connection from="I2I3" to="I3I4" fromLane="0" toLane="1" via=":I3_1_1" dir="s" state="m"/>
    <connection from="I2I3" to="I3J3" fromLane="0" toLane="0" via=":I3_3_0" dir="r" state="m"/>
    <connection from="I2J2" to="J2J3" fromLane="0" toLane="0" via=":J2_6_0" dir="l" state="M"/>
    <connection from="I2J2" to="J2J1" fromLane="1" toLane="1" via=":J2_7_0" dir="r" state="M"/>
    <connection from="I3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_3_0" dir="l" state="M"/>
    <connection from="I3H3" to="H3G3" fromLane="0" toLane="0" via=":H3_4_0" dir="s" state="M"/>
    <connection from="I3H3" to="H3H4" fromLane="1" toLane="0" via=":H3_5_0" dir="r" state="m"/>
    <connection from="I3I2" to="I2J2" fromLane="0" toLane="0" via=":I2_4_0" dir="l" state="M"/>
    <connection from="I3I2" to="I2I1" fromLane="0" toLane="0" via=":I2_5_0" dir="s" state="m"/>
    <connection from="I3I2" to="I2H2" fromLane="0" toLane="1" via=":I2_6_0" dir="r" state="m"/>
    <connection from="I3I4" to="I4H4" fromLane="0" toLane="0" via=":I4_9_0" dir="l" state="M"/>
    <connection from="I3I4" to="I4I5" fromLane="0" toLane="0" via=":I4_10_0" dir="s" state="M"/>
    <connection from="I3I4" to="I4I5" fromLane="1" toLane="1" via=":I4_10_1" dir="s" state="M"/>
    <connection from="I3I4" to="I4J4" fromLane="1" toLane="0" via=":I4_12_0" dir="r" state="m"/>
    <connection from="I3J3" to="J3J4" fromLane="0" toLane="0" via=":J3_2_0" dir="l" state="m"/>
    <connection from="I3J3" to="J3J2" fromLane="0" toLane="0" via=":J3_3_0" dir="r" state="m"/>
    <connection from="I4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_0_0" dir="l" state="m"/>
    <connection from="I4H4" to="H4G4" fromLane="0" toLane="1" via=":H4_1_0" dir="R" state="m"/>
    <connection from="I4H4" to="H4H5" fromLane="0" toLane="1" via=":H4_2_0" dir="r" state="m"/>
    <connection from="I4I3" to="I3J3" fromLane="0" toLane="0" via=":I3_8_0" dir="l" state="m"/>
    <connection from="I4I3" to="I3I2" fromLane="0" toLane="0" via=":I3_9_0" dir="s" state="m"/>
    <connection from="I4I3" to="I3H3" fromLane="0" toLane="1" via=":I3_10_0" dir="r" state="m"/>
    <connection from="I4I5" to="I5H5" fromLane="0" toLane="0" via=":I5_0_0" dir="l" state="M"/>
    <connection from="I4I5" to="I5I6" fromLane="0" toLane="0" via=":I5_1_0" dir="s" state="M"/>
    <connection from="I4I5" to="I5I6" fromLane="1" toLane="1" via=":I5_1_1" dir="s" state="M"/>
    <connection from="I4I5" to="I5J5" fromLane="1" toLane="0" via=":I5_3_0" dir="r" state="m"/>
    <connection from="I4J4" to="J4J5" fromLane="0" toLane="0" via=":J4_2_0" dir="l" state="m"/>
    <connection from="I4J4" to="J4J3" fromLane="0" toLane="0" via=":J4_3_0" dir="r" state="m"/>
    <connection from="I5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_3_0" dir="l" state="M"/>
    <connection from="I5H5" to="H5G5" fromLane="0" toLane="0" via=":H5_4_0" dir="s" state="m"/>
    <connection from="I5H5" to="H5G5" fromLane="0" toLane="1" via=":H5_4_1" dir="s" state="m"/>
    <connection from="I5H5" to="H5H6" fromLane="0" toLane="0" via=":H5_6_0" dir="r" state="m"/>
    <connection from="I5I4" to="I4J4" fromLane="0" toLane="0" via=":I4_3_0" dir="l" state="M"/>
    <connection from="I5I4" to="I4I3" fromLane="0" toLane="0" via=":I4_4_0" dir="s" state="M"/>
    <connection from="I5I4" to="I4H4" fromLane="1" toLane="0" via=":I4_5_0" dir="r" state="m"/>
    <connection from="I5I6" to="I6H6" fromLane="0" toLane="0" via=":I6_0_0" dir="l" state="M"/>
    <connection from="I5I6" to="I6I7" fromLane="0" toLane="0" via=":I6_1_0" dir="s" state="M"/>
    <connection from="I5I6" to="I6I7" fromLane="1" toLane="1" via=":I6_1_1" dir="s" state="M"/>
    <connection from="I5I6" to="I6J6" fromLane="1" toLane="0" via=":I6_3_0" dir="r" state="M"/>
    <connection from="I5J5" to="J5J6" fromLane="0" toLane="0" via=":J5_4_0" dir="l" state="m"/>
    <connection from="I5J5" to="J5J4" fromLane="0" toLane="0" via=":J5_5_0" dir="r" state="m"/>
    <connection from="I6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_3_0" dir="l" state="M"/>
    <connection from="I6H6" to="H6G6" fromLane="0" toLane="1" via=":H6_4_0" dir="s" state="M"/>
    <connection from="I6H6" to="H6H7" fromLane="0" toLane="0" via=":H6_5_0" dir="r" state="m"/>
    <connection from="I6I5" to="I5J5" fromLane="0" toLane="0" via=":I5_7_0" dir="l" state="M"/>
    <connection from="I6I5" to="I5I4" fromLane="0" toLane="1" via=":I5_8_0" dir="s" state="M"/>
    <connection from="I6I5" to="I5H5" fromLane="0" toLane="0" via=":I5_9_0" dir="r" state="m"/>
    <connection from="I6I7" to="I7H7" fromLane="0" toLane="0" via=":I7_9_0" dir="l" state="M"/>
    <connection from="I6I7" to="I7I8" fromLane="0" toLane="0" via=":I7_10_0" dir="s" state="M"/>
    <connection from="I6I7" to="I7I8" fromLane="1" toLane="1" via=":I7_10_1" dir="s" state="M"/>
    <connection from="I6I7" to="I7J7" fromLane="1" toLane="0" via=":I7_12_0" dir="r" state="m"/>
    <connection from="I6J6" to="J6J7" fromLane="0" toLane="0" via=":J6_2_0" dir="l" state="m"/>
    <connection from="I6J6" to="J6J5" fromLane="0" toLane="0" via=":J6_3_0" dir="r" state="m"/>
    <connection from="I7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_3_0" dir="l" state="M"/>
    <connection from="I7H7" to="H7G7" fromLane="0" toLane="1" via=":H7_4_0" dir="s" state="M"/>
    <connection from="I7H7" to="H7H8" fromLane="0" toLane="0" via=":H7_5_0" dir="r" state="m"/>
    <connection from="I7I6" to="I6J6" fromLane="0" toLane="0" via=":I6_7_0" dir="l" state="m"/>
    <connection from="I7I6" to="I6I5" fromLane="0" toLane="0" via=":I6_8_0" dir="s" state="m"/>
    <connection from="I7I6" to="I6H6" fromLane="0" toLane="0" via=":I6_9_0" dir="r" state="m"/>
    <connection from="I7I8" to="I8H8" fromLane="0" toLane="0" via=":I8_0_0" dir="l" state="M"/>
    <connection from="I7I8" to="I8H8" fromLane="1" toLane="1" via=":I8_0_1" dir="l" state="M"/>
    <connection from="I7I8" to="I8J8" fromLane="1" toLane="1" via=":I8_2_0" dir="r" state="M"/>
    <connection from="I7J7" to="J7J8" fromLane="0" toLane="0" via=":J7_2_0" dir="l" state="M"/>
    <connection from="I7J7" to="J7J6" fromLane="0" toLane="0" via=":J7_3_0" dir="r" state="m"/>
    <connection from="I8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_0_0" dir="l" state="M"/>
    <connection from="I8H8" to="H8G8" fromLane="0" toLane="0" via=":H8_1_0" dir="s" state="M"/>
    <connection from="I8H8" to="H8G8" fromLane="1" toLane="1" via=":H8_1_1" dir="s" state="M"/>
    <connection from="I8I7" to="I7J7" fromLane="0" toLane="0" via=":I7_3_0" dir="l" state="M"/>
    <connection from="I8I7" to="I7I6" fromLane="0" toLane="0" via=":I7_4_0" dir="s" state="M"/>
    <connection from="I8I7" to="I7H7" fromLane="1" toLane="0" via=":I7_5_0" dir="r" state="m"/>
    <connection from="I8J8" to="J8J7" fromLane="0" toLane="0" via=":J8_0_0" dir="r" state="M"/>
    <connection from="I8J8" to="J8J7" fromLane="1" toLane="1" via=":J8_0_1" dir="r" state="M"/>
    <connection from="J0I0" to="I0H0" fromLane="0" toLane="0" via=":I0_0_0" dir="s" state="M"/>
    <connection from="J0I0" to="I0I1" fromLane="1" toLane="1" via=":I0_1_0" dir="r" state="m"/>
    <connection from="J0J1" to="J1I1" fromLane="0" toLane="0" via=":J1_5_0" dir="l" state="M"/>
    <connection from="J0J1" to="J1J2" fromLane="0" toLane="1" via=":J1_6_0" dir="s" state="M"/>
    <connection from="J1I1" to="I1I0" fromLane="0" toLane="0" via=":I1_4_0" dir="l" state="m"/>
    <connection from="J1I1" to="I1H1" fromLane="0" toLane="0" via=":I1_5_0" dir="s" state="m"/>
    <connection from="J1I1" to="I1H1" fromLane="0" toLane="1" via=":I1_5_1" dir="s" state="m"/>
    <connection from="J1I1" to="I1I2" fromLane="0" toLane="1" via=":I1_7_0" dir="r" state="m"/>
    <connection from="J1J0" to="J0I0" fromLane="0" toLane="0" via=":J0_0_0" dir="r" state="M"/>
    <connection from="J1J0" to="J0I0" fromLane="1" toLane="1" via=":J0_0_1" dir="r" state="M"/>
    <connection from="J1J2" to="J2I2" fromLane="0" toLane="0" via=":J2_0_0" dir="l" state="M"/>
    <connection from="J1J2" to="J2I2" fromLane="1" toLane="1" via=":J2_0_1" dir="l" state="M"/>
    <connection from="J1J2" to="J2J3" fromLane="1" toLane="0" via=":J2_2_0" dir="s" state="m"/>
    <connection from="J2I2" to="I2I1" fromLane="0" toLane="0" via=":I2_0_0" dir="l" state="M"/>
    <connection from="J2I2" to="I2H2" fromLane="0" toLane="0" via=":I2_1_0" dir="s" state="m"/>
    <connection from="J2I2" to="I2H2" fromLane="1" toLane="1" via=":I2_1_1" dir="s" state="m"/>
    <connection from="J2I2" to="I2I3" fromLane="1" toLane="0" via=":I2_3_0" dir="r" state="m"/>
    <connection from="J2J1" to="J1J0" fromLane="0" toLane="0" via=":J1_0_0" dir="s" state="M"/>
    <connection from="J2J1" to="J1J0" fromLane="1" toLane="1" via=":J1_0_1" dir="s" state="M"/>
    <connection from="J2J1" to="J1I1" fromLane="1" toLane="0" via=":J1_2_0" dir="r" state="m"/>
    <connection from="J2J3" to="J3I3" fromLane="0" toLane="0" via=":J3_4_0" dir="l" state="M"/>
    <connection from="J2J3" to="J3J4" fromLane="0" toLane="0" via=":J3_5_0" dir="s" state="M"/>
    <connection from="J3I3" to="I3I2" fromLane="0" toLane="0" via=":I3_4_0" dir="l" state="M"/>
    <connection from="J3I3" to="I3H3" fromLane="0" toLane="0" via=":I3_5_0" dir="L" state="M"/>
    <connection from="J3I3" to="I3H3" fromLane="1" toLane="1" via=":I3_5_1" dir="L" state="M"/>
    <connection from="J3I3" to="I3I4" fromLane="1" toLane="1" via=":I3_7_0" dir="r" state="m"/>
    <connection from="J3J2" to="J2J1" fromLane="0" toLane="0" via=":J2_3_0" dir="s" state="m"/>
    <connection from="J3J2" to="J2J1" fromLane="0" toLane="1" via=":J2_3_1" dir="s" state="m"/>
    <connection from="J3J2" to="J2I2" fromLane="0" toLane="1" via=":J2_5_0" dir="r" state="m"/>
    <connection from="J3J4" to="J4I4" fromLane="0" toLane="0" via=":J4_4_0" dir="l" state="M"/>
    <connection from="J3J4" to="J4J5" fromLane="0" toLane="0" via=":J4_5_0" dir="s" state="M"/>
    <connection from="J4I4" to="I4I3" fromLane="0" toLane="0" via=":I4_0_0" dir="l" state="m"/>
    <connection from="J4I4" to="I4H4" fromLane="0" toLane="0" via=":I4_1_0" dir="L" state="m"/>
    <connection from="J4I4" to="I4I5" fromLane="1" toLane="1" via=":I4_2_0" dir="r" state="m"/>
    <connection from="J4J3" to="J3J2" fromLane="0" toLane="0" via=":J3_0_0" dir="s" state="M"/>
    <connection from="J4J3" to="J3I3" fromLane="0" toLane="1" via=":J3_1_0" dir="r" state="m"/>
    <connection from="J4J5" to="J5I5" fromLane="0" toLane="0" via=":J5_0_0" dir="l" state="M"/>
    <connection from="J4J5" to="J5J6" fromLane="0" toLane="0" via=":J5_1_0" dir="s" state="M"/>
    <connection from="J5I5" to="I5I4" fromLane="0" toLane="0" via=":I5_4_0" dir="l" state="M"/>
    <connection from="J5I5" to="I5H5" fromLane="0" toLane="0" via=":I5_5_0" dir="s" state="m"/>
    <connection from="J5I5" to="I5I6" fromLane="0" toLane="1" via=":I5_6_0" dir="r" state="m"/>
    <connection from="J5J4" to="J4J3" fromLane="0" toLane="0" via=":J4_0_0" dir="s" state="M"/>
    <connection from="J5J4" to="J4I4" fromLane="0" toLane="1" via=":J4_1_0" dir="r" state="m"/>
    <connection from="J5J6" to="J6I6" fromLane="0" toLane="0" via=":J6_4_0" dir="l" state="M"/>
    <connection from="J5J6" to="J6J7" fromLane="0" toLane="0" via=":J6_5_0" dir="s" state="M"/>
    <connection from="J6I6" to="I6I5" fromLane="0" toLane="0" via=":I6_4_0" dir="l" state="M"/>
    <connection from="J6I6" to="I6H6" fromLane="0" toLane="0" via=":I6_5_0" dir="s" state="m"/>
    <connection from="J6I6" to="I6I7" fromLane="1" toLane="1" via=":I6_6_0" dir="r" state="m"/>
    <connection from="J6J5" to="J5J4" fromLane="0" toLane="0" via=":J5_2_0" dir="s" state="M"/>
    <connection from="J6J5" to="J5I5" fromLane="0" toLane="0" via=":J5_3_0" dir="r" state="m"/>
    <connection from="J6J7" to="J7I7" fromLane="0" toLane="0" via=":J7_4_0" dir="l" state="M"/>
    <connection from="J6J7" to="J7J8" fromLane="0" toLane="1" via=":J7_5_0" dir="s" state="M"/>
    <connection from="J7I7" to="I7I6" fromLane="0" toLane="0" via=":I7_0_0" dir="l" state="m"/>
    <connection from="J7I7" to="I7H7" fromLane="0" toLane="0" via=":I7_1_0" dir="s" state="m"/>
    <connection from="J7I7" to="I7I8" fromLane="1" toLane="1" via=":I7_2_0" dir="r" state="m"/>
    <connection from="J7J6" to="J6J5" fromLane="0" toLane="0" via=":J6_0_0" dir="s" state="M"/>
    <connection from="J7J6" to="J6I6" fromLane="0" toLane="1" via=":J6_1_0" dir="r" state="m"/>
    <connection from="J7J8" to="J8I8" fromLane="0" toLane="0" via=":J8_2_0" dir="l" state="M"/>
    <connection from="J8I8" to="I8I7" fromLane="0" toLane="0" via=":I8_3_0" dir="l" state="M"/>
    <connection from="J8I8" to="I8H8" fromLane="0" toLane="0" via=":I8_4_0" dir="s" state="m"/>
    <connection from="J8I8" to="I8H8" fromLane="0" toLane="1" via=":I8_4_1" dir="s" state="m"/>
    <connection from="J8J7" to="J7J6" fromLane="0" toLane="0" via=":J7_0_0" dir="s" state="M"/>
    <connection from="J8J7" to="J7I7" fromLane="1" toLane="1" via=":J7_1_0" dir="r" state="m"/>

    <connection from=":A0_0" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_1" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A1_0" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_1" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" dir="r" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_0" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" via=":A3_8_0" dir="r" state="m"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_3" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_4" to="A3A4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_5" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_6" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_6" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_1" to="A4A5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_3" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_3" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_5" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_5" to="A4A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_7" to="A4B4" fromLane="0" toLane="1" via=":A4_8_0" dir="r" state="m"/>
    <connection from=":A4_8" to="A4B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A5_1" to="A5A6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A5_2" to="A5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A5_3" to="A5A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A5_4" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_4" to="A5A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_6" to="A5B5" fromLane="0" toLane="0" via=":A5_7_0" dir="r" state="m"/>
    <connection from=":A5_7" to="A5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_0" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_2" to="A6B6" fromLane="0" toLane="1" via=":A6_9_0" dir="r" state="m"/>
    <connection from=":A6_9" to="A6B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A6_3" to="A6A5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A6_4" to="A6A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_4" to="A6A7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A6_6" to="A6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A6_6" to="A6B6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A6_8" to="A6A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A7_1" to="A7B7" fromLane="0" toLane="0" via=":A7_8_0" dir="r" state="m"/>
    <connection from=":A7_8" to="A7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_2" to="A7A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_2" to="A7A6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A7_4" to="A7A8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_5" to="A7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_6" to="A7A6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":A7_6" to="A7A6" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":A8_0" to="A8A7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A8_0" to="A8A7" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A8_2" to="A8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A8_2" to="A8B8" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" dir="r" state="m"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_0" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="1" via=":B1_13_0" dir="r" state="m"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_10" to="B2A2" fromLane="0" toLane="0" via=":B2_15_0" dir="r" state="m"/>
    <connection from=":B2_15" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_12" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_0" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_1" to="B3A3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_2" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_7" to="B3A3" fromLane="0" toLane="0" via=":B3_15_0" dir="r" state="m"/>
    <connection from=":B3_15" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_8" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_10" to="B3B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_12" to="B3B4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B3_14" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" via=":B4_15_0" dir="R" state="m"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="1" toLane="1" via=":B4_15_1" dir="R" state="m"/>
    <connection from=":B4_15" to="B4B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="0" via=":B4_16_0" dir="r" state="m"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B4_10" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4A4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B4_12" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_14" to="B4B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_1" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_2" to="B5B6" fromLane="0" toLane="1" via=":B5_14_0" dir="r" state="m"/>
    <connection from=":B5_14" to="B5B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_4" to="B5B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_6" to="B5A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_9" to="B5B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_10" to="B5A5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_11" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_0" to="B6A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_1" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_1" to="B6B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="1" via=":B6_15_0" dir="r" state="m"/>
    <connection from=":B6_15" to="B6C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_4" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_5" to="B6A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_5" to="B6A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_7" to="B6B7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_8" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_9" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_10" to="B6A6" fromLane="0" toLane="1" via=":B6_16_0" dir="r" state="m"/>
    <connection from=":B6_16" to="B6A6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_11" to="B6B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_12" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_12" to="B6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_14" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_1" to="B7B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_2" to="B7C7" fromLane="0" toLane="0" via=":B7_14_0" dir="r" state="m"/>
    <connection from=":B7_14" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_3" to="B7B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_4" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_4" to="B7A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_6" to="B7B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_7" to="B7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_8" to="B7B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_8" to="B7B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_10" to="B7A7" fromLane="0" toLane="1" via=":B7_15_0" dir="r" state="m"/>
    <connection from=":B7_15" to="B7A7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B7_11" to="B7B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_12" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_13" to="B7B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B8_0" to="B8B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_1" to="B8A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_1" to="B8A8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_3" to="B8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_3" to="B8C8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_5" to="B8B7" fromLane="0" toLane="1" via=":B8_8_0" dir="r" state="m"/>
    <connection from=":B8_8" to="B8B7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B8_6" to="B8A8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_7" to="B8C8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_0" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C2" fromLane="0" toLane="1" via=":C1_14_0" dir="r" state="m"/>
    <connection from=":C1_14" to="C1C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_10" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="1" via=":C2_14_0" dir="r" state="m"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_6" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2B2" fromLane="0" toLane="1" via=":C2_15_0" dir="r" state="m"/>
    <connection from=":C2_15" to="C2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_11" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_0" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_1" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="1" via=":C3_14_0" dir="r" state="m"/>
    <connection from=":C3_14" to="C3C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_10" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_0" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_1" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_2" to="C4C5" fromLane="0" toLane="1" via=":C4_15_0" dir="r" state="m"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_10" to="C4C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_12" to="C4C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_14" to="C4D4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_1" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5D5" fromLane="0" toLane="0" via=":C5_13_0" dir="r" state="m"/>
    <connection from=":C5_13" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_6" to="C5C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_8" to="C5C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_10" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_12" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_0" to="C6C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_1" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_2" to="C6C7" fromLane="0" toLane="0" via=":C6_12_0" dir="r" state="m"/>
    <connection from=":C6_12" to="C6C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_6" to="C6C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_7" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_8" to="C6C5" fromLane="0" toLane="0" via=":C6_13_0" dir="r" state="m"/>
    <connection from=":C6_13" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_9" to="C6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_10" to="C6C7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C6_11" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_1" to="C7C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_1" to="C7C8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_3" to="C7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_4" to="C7C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_5" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_5" to="C7B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_7" to="C7C8" fromLane="0" toLane="1" via=":C7_15_0" dir="r" state="m"/>
    <connection from=":C7_15" to="C7C8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C7_8" to="C7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_9" to="C7C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_9" to="C7C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_11" to="C7B7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C7_12" to="C7C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_13" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_14" to="C7C6" fromLane="0" toLane="1" via=":C7_16_0" dir="r" state="m"/>
    <connection from=":C7_16" to="C7C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C8_0" to="C8C7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C8_1" to="C8B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_1" to="C8B8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C8_3" to="C8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_3" to="C8D8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C8_5" to="C8C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_6" to="C8B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_7" to="C8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_7" to="C8D8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0D1" fromLane="0" toLane="1" via=":D0_7_0" dir="r" state="m"/>
    <connection from=":D0_7" to="D0D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="1" via=":D1_14_0" dir="r" state="m"/>
    <connection from=":D1_14" to="D1E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_3" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_6" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="1" via=":D1_15_0" dir="r" state="m"/>
    <connection from=":D1_15" to="D1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_10" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_11" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="0" via=":D2_12_0" dir="r" state="m"/>
    <connection from=":D2_12" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D1" fromLane="0" toLane="0" via=":D2_13_0" dir="r" state="m"/>
    <connection from=":D2_13" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_0" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_1" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_4" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" via=":D3_14_0" dir="r" state="m"/>
    <connection from=":D3_14" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_10" to="D3D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_4" to="D4D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D5" fromLane="0" toLane="1" via=":D4_16_0" dir="r" state="m"/>
    <connection from=":D4_16" to="D4D5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_12" to="D4D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_15" to="D4D3" fromLane="0" toLane="1" via=":D4_17_0" dir="r" state="m"/>
    <connection from=":D4_17" to="D4D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_1" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_2" to="D5E5" fromLane="0" toLane="0" via=":D5_13_0" dir="r" state="m"/>
    <connection from=":D5_13" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_3" to="D5D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_5" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_6" to="D5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_7" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_7" to="D5D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_9" to="D5C5" fromLane="0" toLane="0" via=":D5_14_0" dir="r" state="m"/>
    <connection from=":D5_14" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_10" to="D5D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_11" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_12" to="D5D4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_1" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_1" to="D6D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_4" to="D6D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_7" to="D6D7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_8" to="D6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_9" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_9" to="D6D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_11" to="D6C6" fromLane="0" toLane="1" via=":D6_16_0" dir="r" state="m"/>
    <connection from=":D6_16" to="D6C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_12" to="D6D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_15" to="D6D5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D7_0" to="D7D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_1" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_1" to="D7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_3" to="D7D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_4" to="D7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_5" to="D7D6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D7_6" to="D7C7" fromLane="0" toLane="1" via=":D7_13_0" dir="r" state="m"/>
    <connection from=":D7_13" to="D7C7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D7_7" to="D7D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_8" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_9" to="D7D6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D7_10" to="D7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_11" to="D7D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_12" to="D7E7" fromLane="0" toLane="0" via=":D7_14_0" dir="r" state="m"/>
    <connection from=":D7_14" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_0" to="D8D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_1" to="D8C8" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D8_2" to="D8E8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D8_3" to="D8D7" fromLane="0" toLane="0" via=":D8_6_0" dir="r" state="m"/>
    <connection from=":D8_6" to="D8D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_4" to="D8C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_5" to="D8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E0_3" to="E0F0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="0" toLane="1" via=":E0_8_0" dir="r" state="m"/>
    <connection from=":E0_8" to="E0D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E0_5" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_6" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_6" to="E0F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_1" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1F1" fromLane="0" toLane="1" via=":E1_15_0" dir="r" state="m"/>
    <connection from=":E1_15" to="E1F1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E1_4" to="E1E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E1_6" to="E1E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1F1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E1_8" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_8" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_10" to="E1D1" fromLane="0" toLane="0" via=":E1_16_0" dir="r" state="m"/>
    <connection from=":E1_16" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_12" to="E1F1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E1_12" to="E1F1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E1_14" to="E1E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_1" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2F2" fromLane="0" toLane="0" via=":E2_14_0" dir="r" state="m"/>
    <connection from=":E2_14" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E2_8" to="E2F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_9" to="E2E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_10" to="E2D2" fromLane="0" toLane="1" via=":E2_15_0" dir="r" state="m"/>
    <connection from=":E2_15" to="E2D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_12" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E3_0" to="E3E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_1" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E3_4" to="E3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_5" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_6" to="E3D3" fromLane="0" toLane="1" via=":E3_14_0" dir="r" state="m"/>
    <connection from=":E3_14" to="E3D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E3_7" to="E3E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_8" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_10" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="0" toLane="0" via=":E3_15_0" dir="r" state="m"/>
    <connection from=":E3_15" to="E3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_0" to="E4E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_1" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4E5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E4_4" to="E4F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_5" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_7" to="E4D4" fromLane="0" toLane="1" via=":E4_16_0" dir="r" state="m"/>
    <connection from=":E4_16" to="E4D4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E4_8" to="E4E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_9" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_9" to="E4F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_11" to="E4E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E4_12" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_13" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_13" to="E4E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_15" to="E4F4" fromLane="0" toLane="1" via=":E4_17_0" dir="r" state="m"/>
    <connection from=":E4_17" to="E4F4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E5_0" to="E5E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_1" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_1" to="E5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_3" to="E5E6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E5_4" to="E5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_5" to="E5E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E5_6" to="E5D5" fromLane="0" toLane="1" via=":E5_14_0" dir="r" state="m"/>
    <connection from=":E5_14" to="E5D5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E5_7" to="E5E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_8" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_9" to="E5E4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E5_10" to="E5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_11" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_11" to="E5E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_13" to="E5F5" fromLane="0" toLane="0" via=":E5_15_0" dir="r" state="m"/>
    <connection from=":E5_15" to="E5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_1" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_2" to="E6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_3" to="E6E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_4" to="E6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_4" to="E6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_6" to="E6E7" fromLane="0" toLane="0" via=":E6_13_0" dir="r" state="m"/>
    <connection from=":E6_13" to="E6E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_7" to="E6F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_8" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_9" to="E6D6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E6_10" to="E6E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_11" to="E6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_12" to="E6E5" fromLane="0" toLane="0" via=":E6_14_0" dir="r" state="m"/>
    <connection from=":E6_14" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_0" to="E7E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_1" to="E7D7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E7_2" to="E7E8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E7_3" to="E7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_4" to="E7E6" fromLane="0" toLane="0" via=":E7_12_0" dir="R" state="m"/>
    <connection from=":E7_12" to="E7E6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E7_5" to="E7D7" fromLane="0" toLane="0" via=":E7_13_0" dir="r" state="m"/>
    <connection from=":E7_13" to="E7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_6" to="E7E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_7" to="E7F7" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E7_8" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_9" to="E7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_10" to="E7E8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E7_11" to="E7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_0" to="E8D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_0" to="E8D8" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E8_2" to="E8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_3" to="E8E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_4" to="E8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_4" to="E8D8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E8_6" to="E8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_7" to="E8E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_2" to="F0F1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F0_3" to="F0G0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F0_4" to="F0E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F0_5" to="F0F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F0_6" to="F0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_6" to="F0G0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F1_1" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_1" to="F1F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_3" to="F1G1" fromLane="0" toLane="0" via=":F1_15_0" dir="r" state="m"/>
    <connection from=":F1_15" to="F1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_4" to="F1F0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_5" to="F1E1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F1_6" to="F1F2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F1_7" to="F1G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_8" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_8" to="F1F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_10" to="F1E1" fromLane="0" toLane="0" via=":F1_16_0" dir="r" state="m"/>
    <connection from=":F1_16" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_11" to="F1F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_12" to="F1G1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F1_13" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_13" to="F1F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_1" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_2" to="F2G2" fromLane="0" toLane="1" via=":F2_13_0" dir="r" state="m"/>
    <connection from=":F2_13" to="F2G2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F2_3" to="F2F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_4" to="F2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_5" to="F2F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_6" to="F2G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_7" to="F2F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F2_8" to="F2E2" fromLane="0" toLane="0" via=":F2_14_0" dir="r" state="m"/>
    <connection from=":F2_14" to="F2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_9" to="F2F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_10" to="F2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_10" to="F2G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_12" to="F2F1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F3_0" to="F3F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_1" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_1" to="F3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_4" to="F3G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_5" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_6" to="F3E3" fromLane="0" toLane="1" via=":F3_14_0" dir="r" state="m"/>
    <connection from=":F3_14" to="F3E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F3_7" to="F3F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_8" to="F3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_8" to="F3G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_10" to="F3F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_11" to="F3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_12" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_13" to="F3G3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F4_0" to="F4F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_1" to="F4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_2" to="F4F5" fromLane="0" toLane="0" via=":F4_13_0" dir="r" state="m"/>
    <connection from=":F4_13" to="F4F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_3" to="F4G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_4" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_4" to="F4F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_6" to="F4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_7" to="F4F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_8" to="F4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_9" to="F4F3" fromLane="0" toLane="1" via=":F4_14_0" dir="r" state="m"/>
    <connection from=":F4_14" to="F4F3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F4_10" to="F4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_11" to="F4F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_12" to="F4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_0" to="F5F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_1" to="F5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_2" to="F5F6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F5_3" to="F5G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_4" to="F5F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_4" to="F5F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_6" to="F5E5" fromLane="0" toLane="0" via=":F5_13_0" dir="r" state="m"/>
    <connection from=":F5_13" to="F5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_7" to="F5F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_8" to="F5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_9" to="F5F4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F5_10" to="F5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_11" to="F5F6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F5_12" to="F5G5" fromLane="0" toLane="0" via=":F5_14_0" dir="r" state="m"/>
    <connection from=":F5_14" to="F5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_0" to="F6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_1" to="F6F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_1" to="F6F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_3" to="F6G6" fromLane="0" toLane="0" via=":F6_15_0" dir="r" state="m"/>
    <connection from=":F6_15" to="F6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_4" to="F6F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_5" to="F6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_5" to="F6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_7" to="F6F7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F6_8" to="F6G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_9" to="F6F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_9" to="F6F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_11" to="F6E6" fromLane="0" toLane="1" via=":F6_16_0" dir="r" state="m"/>
    <connection from=":F6_16" to="F6E6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F6_12" to="F6F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_13" to="F6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_14" to="F6F5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F7_0" to="F7F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_1" to="F7E7" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F7_2" to="F7F8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F7_3" to="F7G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_4" to="F7F6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F7_5" to="F7E7" fromLane="0" toLane="0" via=":F7_13_0" dir="r" state="m"/>
    <connection from=":F7_13" to="F7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_6" to="F7F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_7" to="F7G7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F7_8" to="F7F6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F7_9" to="F7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_10" to="F7F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_10" to="F7F8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F7_12" to="F7G7" fromLane="0" toLane="0" via=":F7_14_0" dir="r" state="m"/>
    <connection from=":F7_14" to="F7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_0" to="F8E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_0" to="F8E8" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":F8_2" to="F8G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_3" to="F8F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_4" to="F8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_4" to="F8E8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F8_6" to="F8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_7" to="F8F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_1" to="G0G1" fromLane="0" toLane="0" via=":G0_7_0" dir="r" state="m"/>
    <connection from=":G0_7" to="G0G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_2" to="G0H0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G0_3" to="G0F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_4" to="G0G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G0_5" to="G0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_5" to="G0H0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_0" to="G1G0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_1" to="G1F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":G1_2" to="G1G2" fromLane="0" toLane="0" via=":G1_12_0" dir="r" state="m"/>
    <connection from=":G1_12" to="G1G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_3" to="G1H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_4" to="G1G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_5" to="G1F1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G1_6" to="G1G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_7" to="G1H1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":G1_8" to="G1G0" fromLane="0" toLane="0" via=":G1_13_0" dir="r" state="m"/>
    <connection from=":G1_13" to="G1G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_9" to="G1F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_10" to="G1G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_11" to="G1H1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G2_0" to="G2F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_1" to="G2G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_2" to="G2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_3" to="G2G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_4" to="G2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_5" to="G2G3" fromLane="0" toLane="0" via=":G2_12_0" dir="r" state="m"/>
    <connection from=":G2_12" to="G2G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_6" to="G2H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_7" to="G2G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_8" to="G2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_9" to="G2G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_10" to="G2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_11" to="G2G1" fromLane="0" toLane="0" via=":G2_13_0" dir="r" state="m"/>
    <connection from=":G2_13" to="G2G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_0" to="G3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_1" to="G3G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_1" to="G3G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_3" to="G3H3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G3_4" to="G3G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_5" to="G3F3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":G3_6" to="G3G4" fromLane="0" toLane="1" via=":G3_14_0" dir="r" state="m"/>
    <connection from=":G3_14" to="G3G4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G3_7" to="G3H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_8" to="G3G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_9" to="G3F3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G3_10" to="G3G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_11" to="G3H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_11" to="G3H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_13" to="G3G2" fromLane="0" toLane="0" via=":G3_15_0" dir="r" state="m"/>
    <connection from=":G3_15" to="G3G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_0" to="G4G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_1" to="G4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_1" to="G4F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_3" to="G4G5" fromLane="0" toLane="0" via=":G4_14_0" dir="r" state="m"/>
    <connection from=":G4_14" to="G4G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_4" to="G4H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_5" to="G4G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_6" to="G4F4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G4_7" to="G4G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_8" to="G4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_8" to="G4H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_10" to="G4G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_11" to="G4F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_12" to="G4G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_13" to="G4H4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G5_0" to="G5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_1" to="G5G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_2" to="G5H5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G5_3" to="G5G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_4" to="G5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_5" to="G5G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_6" to="G5H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_7" to="G5G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_8" to="G5F5" fromLane="0" toLane="0" via=":G5_13_0" dir="r" state="m"/>
    <connection from=":G5_13" to="G5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_9" to="G5G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_10" to="G5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_10" to="G5H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_12" to="G5G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_0" to="G6G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_1" to="G6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_1" to="G6F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_3" to="G6G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_4" to="G6H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_5" to="G6G5" fromLane="0" toLane="0" via=":G6_14_0" dir="R" state="m"/>
    <connection from=":G6_14" to="G6G5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":G6_5" to="G6G5" fromLane="1" toLane="1" via=":G6_14_1" dir="R" state="m"/>
    <connection from=":G6_14" to="G6G5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":G6_7" to="G6F6" fromLane="0" toLane="1" via=":G6_15_0" dir="r" state="m"/>
    <connection from=":G6_15" to="G6F6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G6_8" to="G6G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_9" to="G6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_10" to="G6G5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G6_11" to="G6F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_12" to="G6G7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":G6_13" to="G6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_0" to="G7F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_1" to="G7G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_2" to="G7H7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G7_3" to="G7G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_4" to="G7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_5" to="G7G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_6" to="G7H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_7" to="G7G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_7" to="G7G6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G7_9" to="G7F7" fromLane="0" toLane="0" via=":G7_14_0" dir="r" state="m"/>
    <connection from=":G7_14" to="G7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_10" to="G7G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_11" to="G7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_11" to="G7H7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G7_13" to="G7G6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G8_0" to="G8G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_0" to="G8G7" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":G8_2" to="G8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_3" to="G8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_4" to="G8G7" fromLane="0" toLane="1" via=":G8_7_0" dir="r" state="m"/>
    <connection from=":G8_7" to="G8G7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G8_5" to="G8F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_6" to="G8H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H0_2" to="H0H1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H0_3" to="H0I0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H0_3" to="H0I0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":H0_5" to="H0G0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H0_6" to="H0H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H0_7" to="H0I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_7" to="H0I0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_0" to="H1G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_1" to="H1H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_1" to="H1H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_3" to="H1I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_4" to="H1H0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_5" to="H1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_6" to="H1H2" fromLane="0" toLane="1" via=":H1_14_0" dir="r" state="m"/>
    <connection from=":H1_14" to="H1H2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H1_7" to="H1I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_8" to="H1H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_8" to="H1H0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_10" to="H1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_11" to="H1H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_12" to="H1I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_13" to="H1H0" fromLane="0" toLane="1" via=":H1_15_0" dir="r" state="m"/>
    <connection from=":H1_15" to="H1H0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H2_0" to="H2H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_1" to="H2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_1" to="H2G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H2_3" to="H2H3" fromLane="0" toLane="0" via=":H2_13_0" dir="r" state="m"/>
    <connection from=":H2_13" to="H2H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_4" to="H2I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_5" to="H2H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_6" to="H2G2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H2_7" to="H2H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_8" to="H2I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_9" to="H2H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_10" to="H2G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_11" to="H2H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_12" to="H2I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_0" to="H3G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_1" to="H3H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_2" to="H3I3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H3_3" to="H3H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_4" to="H3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_5" to="H3H4" fromLane="0" toLane="0" via=":H3_13_0" dir="r" state="m"/>
    <connection from=":H3_13" to="H3H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_6" to="H3I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_7" to="H3H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_8" to="H3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_9" to="H3H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_10" to="H3I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_10" to="H3I3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H3_12" to="H3H2" fromLane="0" toLane="0" via=":H3_14_0" dir="r" state="m"/>
    <connection from=":H3_14" to="H3H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_0" to="H4H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_1" to="H4G4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":H4_2" to="H4H5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H4_3" to="H4I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_4" to="H4H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_5" to="H4G4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H4_6" to="H4H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_7" to="H4I4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":H4_7" to="H4I4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":H4_9" to="H4H3" fromLane="0" toLane="0" via=":H4_14_0" dir="r" state="m"/>
    <connection from=":H4_14" to="H4H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_10" to="H4G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_11" to="H4H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_11" to="H4H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H4_13" to="H4I4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H5_0" to="H5G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_1" to="H5H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_2" to="H5I5" fromLane="0" toLane="0" via=":H5_14_0" dir="r" state="m"/>
    <connection from=":H5_14" to="H5I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_3" to="H5H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_4" to="H5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_4" to="H5G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_6" to="H5H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_7" to="H5I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_8" to="H5H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_8" to="H5H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_10" to="H5G5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H5_11" to="H5H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_12" to="H5I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_13" to="H5H4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H6_0" to="H6G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_1" to="H6H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_2" to="H6I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_3" to="H6H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_4" to="H6G6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":H6_5" to="H6H7" fromLane="0" toLane="0" via=":H6_12_0" dir="r" state="m"/>
    <connection from=":H6_12" to="H6H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_6" to="H6I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_7" to="H6H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_8" to="H6G6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H6_9" to="H6H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_10" to="H6I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_11" to="H6H5" fromLane="0" toLane="0" via=":H6_13_0" dir="r" state="m"/>
    <connection from=":H6_13" to="H6H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_0" to="H7G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_1" to="H7H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_2" to="H7I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_3" to="H7H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_4" to="H7G7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":H7_5" to="H7H8" fromLane="0" toLane="0" via=":H7_12_0" dir="r" state="m"/>
    <connection from=":H7_12" to="H7H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_6" to="H7I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_7" to="H7H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_8" to="H7G7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":H7_9" to="H7H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_10" to="H7I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_11" to="H7H6" fromLane="0" toLane="0" via=":H7_13_0" dir="r" state="m"/>
    <connection from=":H7_13" to="H7H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_0" to="H8H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_1" to="H8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_1" to="H8G8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H8_3" to="H8I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_4" to="H8H7" fromLane="0" toLane="0" via=":H8_7_0" dir="r" state="m"/>
    <connection from=":H8_7" to="H8H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_5" to="H8G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_6" to="H8I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I0_0" to="I0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I0_1" to="I0I1" fromLane="0" toLane="1" via=":I0_7_0" dir="r" state="m"/>
    <connection from=":I0_7" to="I0I1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I0_2" to="I0J0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I0_3" to="I0H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I0_4" to="I0I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I0_4" to="I0I1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":I0_6" to="I0J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_0" to="I1H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_1" to="I1I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_1" to="I1I2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I1_3" to="I1J1" fromLane="0" toLane="0" via=":I1_14_0" dir="r" state="m"/>
    <connection from=":I1_14" to="I1J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_4" to="I1I0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_5" to="I1H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_5" to="I1H1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I1_7" to="I1I2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I1_8" to="I1J1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_9" to="I1I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_10" to="I1H1" fromLane="0" toLane="1" via=":I1_15_0" dir="r" state="m"/>
    <connection from=":I1_15" to="I1H1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I1_11" to="I1I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_12" to="I1J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_13" to="I1I0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_0" to="I2I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_1" to="I2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_1" to="I2H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I2_3" to="I2I3" fromLane="0" toLane="0" via=":I2_14_0" dir="r" state="m"/>
    <connection from=":I2_14" to="I2I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_4" to="I2J2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_5" to="I2I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_6" to="I2H2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I2_7" to="I2I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_8" to="I2J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_8" to="I2J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I2_10" to="I2I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_11" to="I2H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_12" to="I2I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_13" to="I2J2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I3_0" to="I3H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_1" to="I3I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_1" to="I3I4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I3_3" to="I3J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_4" to="I3I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_5" to="I3H3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":I3_5" to="I3H3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":I3_7" to="I3I4" fromLane="0" toLane="1" via=":I3_14_0" dir="r" state="m"/>
    <connection from=":I3_14" to="I3I4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I3_8" to="I3J3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_9" to="I3I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_10" to="I3H3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I3_11" to="I3I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_12" to="I3J3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":I3_13" to="I3I2" fromLane="0" toLane="0" via=":I3_15_0" dir="r" state="m"/>
    <connection from=":I3_15" to="I3I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_0" to="I4I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_1" to="I4H4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":I4_2" to="I4I5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I4_3" to="I4J4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_4" to="I4I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_5" to="I4H4" fromLane="0" toLane="0" via=":I4_13_0" dir="r" state="m"/>
    <connection from=":I4_13" to="I4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_6" to="I4I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_7" to="I4J4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":I4_8" to="I4I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_9" to="I4H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_10" to="I4I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_10" to="I4I5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I4_12" to="I4J4" fromLane="0" toLane="0" via=":I4_14_0" dir="r" state="m"/>
    <connection from=":I4_14" to="I4J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_0" to="I5H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_1" to="I5I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_1" to="I5I6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I5_3" to="I5J5" fromLane="0" toLane="0" via=":I5_13_0" dir="r" state="m"/>
    <connection from=":I5_13" to="I5J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_4" to="I5I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_5" to="I5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_6" to="I5I6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I5_7" to="I5J5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_8" to="I5I4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":I5_9" to="I5H5" fromLane="0" toLane="0" via=":I5_14_0" dir="r" state="m"/>
    <connection from=":I5_14" to="I5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_10" to="I5I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_11" to="I5J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_12" to="I5I4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I6_0" to="I6H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_1" to="I6I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_1" to="I6I7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I6_3" to="I6J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_4" to="I6I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_5" to="I6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_6" to="I6I7" fromLane="0" toLane="1" via=":I6_13_0" dir="r" state="m"/>
    <connection from=":I6_13" to="I6I7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I6_7" to="I6J6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_8" to="I6I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_9" to="I6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_10" to="I6I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_11" to="I6J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_12" to="I6I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_0" to="I7I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_1" to="I7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_2" to="I7I8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I7_3" to="I7J7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_4" to="I7I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_5" to="I7H7" fromLane="0" toLane="0" via=":I7_13_0" dir="r" state="m"/>
    <connection from=":I7_13" to="I7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_6" to="I7I8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_7" to="I7J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_8" to="I7I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_9" to="I7H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_10" to="I7I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_10" to="I7I8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I7_12" to="I7J7" fromLane="0" toLane="0" via=":I7_14_0" dir="r" state="m"/>
    <connection from=":I7_14" to="I7J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_0" to="I8H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_0" to="I8H8" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":I8_2" to="I8J8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":I8_3" to="I8I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_4" to="I8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_4" to="I8H8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I8_6" to="I8J8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_6" to="I8J8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I8_8" to="I8I7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_0" to="J0I0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_0" to="J0I0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J0_2" to="J0J1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_0" to="J1J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0" to="J1J0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2" to="J1I1" fromLane="0" toLane="0" via=":J1_7_0" dir="r" state="m"/>
    <connection from=":J1_7" to="J1I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_3" to="J1J2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_4" to="J1J0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_5" to="J1I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_6" to="J1J2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0" to="J2I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_0" to="J2I2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J2_2" to="J2J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3" to="J2J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3" to="J2J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_5" to="J2I2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J2_6" to="J2J3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_7" to="J2J1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_0" to="J3J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1" to="J3I3" fromLane="0" toLane="1" via=":J3_6_0" dir="r" state="m"/>
    <connection from=":J3_6" to="J3I3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_2" to="J3J4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_3" to="J3J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_4" to="J3I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_5" to="J3J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0" to="J4J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1" to="J4I4" fromLane="0" toLane="1" via=":J4_6_0" dir="r" state="m"/>
    <connection from=":J4_6" to="J4I4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J4_2" to="J4J5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J4_3" to="J4J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_4" to="J4I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J4_5" to="J4J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0" to="J5I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J5_1" to="J5J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2" to="J5J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3" to="J5I5" fromLane="0" toLane="0" via=":J5_6_0" dir="r" state="m"/>
    <connection from=":J5_6" to="J5I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_4" to="J5J6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J5_5" to="J5J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_0" to="J6J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1" to="J6I6" fromLane="0" toLane="1" via=":J6_6_0" dir="r" state="m"/>
    <connection from=":J6_6" to="J6I6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J6_2" to="J6J7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J6_3" to="J6J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_4" to="J6I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J6_5" to="J6J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_0" to="J7J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_1" to="J7I7" fromLane="0" toLane="1" via=":J7_6_0" dir="r" state="m"/>
    <connection from=":J7_6" to="J7I7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J7_2" to="J7J8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J7_3" to="J7J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_4" to="J7I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J7_5" to="J7J8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J8_0" to="J8J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_0" to="J8J7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J8_2" to="J8I8" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
