<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2-D tank with two floating bodies linked as DualSPHysics + Chrono cases link them    -->
<!-- (execution/special/chrono link_*): a flap hinged to the bed (an oscillating wave      -->
<!-- surge converter's paddle, with a torsional spring-damper), a buoy moored by a linear -->
<!-- spring and a Coulomb damper to the bed, and a heavy box in the water hung from a ball -->
<!-- joint off its vertical (a pendulum); a pulley switched off.                           -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="2.1" y="0" z="1.0" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="2" y="2" z="0.4" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="2" y="2" z="0.8" />
                    </drawbox>
                    <setmkbound mk="51" />
                    <drawbox><boxfill>solid</boxfill><point x="0.6" y="-1" z="0.04" /><size x="0.06" y="2" z="0.3" /></drawbox>
                    <setmkbound mk="52" />
                    <drawbox><boxfill>solid</boxfill><point x="1.3" y="-1" z="0.3" /><size x="0.2" y="2" z="0.14" /></drawbox>
                    <setmkbound mk="53" />
                    <drawbox><boxfill>solid</boxfill><point x="0.2" y="-1" z="0.15" /><size x="0.1" y="2" z="0.1" /></drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="51" relativeweight="0.5" comment="The flap" />
            <floating mkbound="52" relativeweight="0.6" comment="The buoy" />
            <floating mkbound="53" relativeweight="2" comment="The pendulum" />
        </floatings>
    </casedef>
    <execution>
        <special>
            <chrono>
                <savedata value="0.01" />
                <schemescale value="1" />
                <bodyfloating id="flap" mkbound="51" />
                <bodyfloating id="buoy" mkbound="52" />
                <bodyfloating id="bob" mkbound="53" />
                <bodyfixed id="bed" mkbound="0" />
                <link_hinge idbody1="flap" idbody2="domain">
                    <rotpoint x="0.63" y="0" z="0.03" comment="on the bed, below the flap" />
                    <rotvector x="0" y="1" z="0" />
                    <stiffness value="5" />
                    <damping value="0.5" />
                </link_hinge>
                <link_linearspring idbody1="bed" idbody2="buoy">
                    <point_fb1 x="1.4" y="0" z="0.0" />
                    <point_fb2 x="1.4" y="0" z="0.3" />
                    <stiffness value="200" />
                    <damping value="2" />
                    <rest_length value="0.25" />
                    <savevtk><nside value="16" /><radius value="3" /><length value="1" /></savevtk>
                </link_linearspring>
                <link_coulombdamping idbody1="buoy" idbody2="domain">
                    <point_fb1 x="1.5" y="0" z="0.37" />
                    <point_fb2 x="1.9" y="0" z="0.37" />
                    <damping value="0.2" />
                </link_coulombdamping>
                <link_spheric idbody1="bob">
                    <rotpoint x="0.32" y="0" z="0.35" comment="0.15 m above the bob's centre, 0.07 m aside" />
                    <damping value="0.01" />
                </link_spheric>
                <link_pulley idbody1="flap" idbody2="buoy" active="false">
                    <rotpoint x="1.0" y="0" z="0.5" />
                    <rotvector x="0" y="1" z="0" />
                    <radius value="0.3" />
                    <radius2 value="0.05" />
                </link_pulley>
            </chrono>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="RigidAlgorithm" value="3" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.01" />
        </parameters>
    </execution>
</case>
