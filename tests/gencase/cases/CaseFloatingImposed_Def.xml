<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2-D tank with three floating boxes half in the water, in the style of GenCase's case    -->
<!-- template (casedef/floatings, mkbound 8-11): mk 51 towed at an imposed velocity along x -->
<!-- (inline <vel> rows, a ramp then a jump), its pitch held by an imposed angularvel of 0  -->
<!-- and z left free; mk 52 pushed by an external force read from a data file and an      -->
<!-- inline torque of 0; mk 53 left alone.                                                  -->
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
                    <drawbox><boxfill>solid</boxfill><point x="0.4" y="-1" z="0.34" /><size x="0.1" y="2" z="0.1" /></drawbox>
                    <setmkbound mk="52" />
                    <drawbox><boxfill>solid</boxfill><point x="1.0" y="-1" z="0.34" /><size x="0.1" y="2" z="0.1" /></drawbox>
                    <setmkbound mk="53" />
                    <drawbox><boxfill>solid</boxfill><point x="1.5" y="-1" z="0.34" /><size x="0.1" y="2" z="0.1" /></drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="51" relativeweight="0.5">
                <linearvel units_comment="m/s">
                    <vel time="0" x="0" z="none" />
                    <vel time="0.05" x="0.2" z="none" />
                    <vel time="0.05" x="0.1" />
                </linearvel>
                <angularvel units_comment="rad/s">
                    <vel time="0" x="none" y="0" z="none" />
                </angularvel>
            </floating>
            <floating mkbound="52" relativeweight="0.5">
                <linearforce file="CaseFloatingImposed_force.csv" units_comment="N" />
                <angularforce>
                    <force time="0" x="0" y="0" z="0" />
                </angularforce>
            </floating>
            <floating mkbound="53" relativeweight="0.5" />
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.01" />
        </parameters>
    </execution>
</case>
