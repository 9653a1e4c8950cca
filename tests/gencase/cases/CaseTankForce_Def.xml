<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2-D tank of still water, 0.5 m long, 0.2 m deep (40 rows of dp = 5 mm), with         -->
<!-- DualSPHysics' <force> gauges on its two solids: mkbound 0 (bottom and left wall) and  -->
<!-- mkbound 1 (right wall). At rest the bottom carries the water's weight and each side   -->
<!-- wall the hydrostatic thrust rho g H^2 / 2.                                             -->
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
            <definition dp="0.005">
                <pointmin x="-0.05" y="0" z="-0.05" />
                <pointmax x="0.55" y="0" z="0.35" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0" /><size x="0.5" y="2" z="0.2" /></drawbox>
                    <setmkbound mk="0" />
                    <drawbox><boxfill>bottom | left</boxfill><point x="0" y="-1" z="0" /><size x="0.5" y="2" z="0.3" /></drawbox>
                    <setmkbound mk="1" />
                    <drawbox><boxfill>right</boxfill><point x="0" y="-1" z="0.005" /><size x="0.5" y="2" z="0.295" /></drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <gauges>
                <default>
                    <computedt value="0.0025" />
                    <computetime start="0.05" end="1" />
                </default>
                <force name="Bed">
                    <savevtkpart value="false" />
                    <output value="true" />
                    <target mkbound="0" />
                </force>
                <force name="RightWall">
                    <target mkbound="1" comment="the wall facing -x" />
                </force>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="3" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.05" />
        </parameters>
    </execution>
</case>
