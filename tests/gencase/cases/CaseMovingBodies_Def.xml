<?xml version="1.0" encoding="UTF-8" ?>
<!-- Small 2-D dam break with moving bodies, in the style of DualSPHysics' motion examples:
     a flap (mkbound 1) swings about its foot with mvrotsinu after a short wait, and a
     block (mkbound 2) follows the positions of CaseMovingBodies_motion.csv (mvrectfile). -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <hswl value="0" auto="true" units_comment="metres (m)" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.1" y="0" z="0.8" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="0.3" y="2" z="0.3" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.6" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.7" y="-1" z="0.06" />
                        <size x="0.04" y="2" z="0.2" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.46" y="-1" z="0.4" />
                        <size x="0.06" y="2" z="0.06" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0.005" />
                <mvrotsinu id="1" duration="1" anglesunits="degrees">
                    <freq v="4" units_comment="1/s" />
                    <ampl v="10" units_comment="degrees" />
                    <phase v="0" units_comment="degrees" />
                    <axisp1 x="0.72" y="0" z="0.06" />
                    <axisp2 x="0.72" y="1" z="0.06" />
                </mvrotsinu>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0" />
                <mvrectfile id="1" duration="1">
                    <file name="CaseMovingBodies_motion.csv" fields="3" fieldtime="0" fieldx="1" fieldz="2" />
                </mvrectfile>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="0.03" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" units_comment="seconds" />
        </parameters>
    </execution>
</case>
