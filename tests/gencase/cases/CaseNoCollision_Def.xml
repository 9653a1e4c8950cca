<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2-D: a floating block twice as dense as water resting on a dry bed, Chrono's collisions -->
<!-- switched off (<collision activate="false" />, _FmtXML_Chrono.xml). Without contacts   -->
<!-- nothing holds it: it falls through the bed as in a vacuum. A pool at the far end keeps -->
<!-- the case a fluid case; it does not reach the block in the 0.2 s the test runs.         -->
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
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="1.5" y="0" z="0.5" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.8" y="-1" z="0.01" />
                        <size x="0.19" y="2" z="0.09" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="-0.03" />
                        <size x="1" y="2" z="0.03" />
                    </drawbox>
                    <!-- the block: 7 x 7 particles; its real surface (dp/2 beyond them) meets the bed's -->
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.1" y="-1" z="0.01" />
                        <size x="0.06" y="2" z="0.06" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" relativeweight="2" />
        </floatings>
    </casedef>
    <execution>
        <special>
            <chrono>
                <collision activate="false" />
            </chrono>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="Kernel" value="2" comment="Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="Artificial" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="0" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="RigidAlgorithm" value="3" />
            <parameter key="TimeMax" value="0.2" />
            <parameter key="TimeOut" value="0.05" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="-1" />
                <posmax x="default" y="default" z="default + 0.1" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
