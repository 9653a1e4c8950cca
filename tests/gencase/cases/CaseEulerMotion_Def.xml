<?xml version="1.0" encoding="UTF-8" ?>
<!-- Small 3-D tank with a block that turns and travels by Euler-angle motion files, in the
     style of DualSPHysics' motion examples (mvrotadvfile, then mvpathfile): intrinsic ZYX
     angles about the block's centre for 0.1 s, then a path with extrinsic XYZ angles about
     a centre that travels with it. CaseEulerMotion_rot.dat and CaseEulerMotion_path.dat
     hold the rows. -->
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
            <definition dp="0.04">
                <pointmin x="-0.1" y="-0.1" z="-0.1" />
                <pointmax x="0.9" y="0.5" z="0.6" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0" /><size x="0.3" y="0.4" z="0.2" /></drawbox>
                    <setmkbound mk="0" />
                    <drawbox><boxfill>all</boxfill><point x="0" y="0" z="0" /><size x="0.8" y="0.4" z="0.5" /></drawbox>
                    <setmkbound mk="3" />
                    <drawbox><boxfill>solid</boxfill><point x="0.5" y="0.12" z="0.2" /><size x="0.12" y="0.16" z="0.08" /></drawbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="3">
                <begin mov="1" start="0" />
                <mvrotadvfile id="1" duration="0.1" anglesunits="degrees" next="2">
                    <file name="CaseEulerMotion_rot.dat" fields="4" fieldtime="0" fieldang1="1" fieldang2="2" fieldang3="3" />
                    <center x="0.56" y="0.2" z="0.24" />
                    <intrinsic value="true" />
                    <axes value="ZYX" />
                </mvrotadvfile>
                <mvpathfile id="2" duration="0.2" anglesunits="radians">
                    <file name="CaseEulerMotion_path.dat" fields="7" fieldtime="0" fieldx="1" fieldy="2" fieldz="3" fieldang1="4" fieldang2="5" fieldang3="6" />
                    <center x="0.56" y="0.2" z="0.24" />
                    <movecenter value="true" />
                    <intrinsic value="false" />
                    <axes value="XYZ" />
                </mvpathfile>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="TimeMax" value="0.3" />
            <parameter key="TimeOut" value="0.1" />
        </parameters>
    </execution>
</case>
