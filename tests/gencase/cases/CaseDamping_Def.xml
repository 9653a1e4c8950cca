<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2-D tank of water all moving at 0.5 m/s in x, with the two absorbers DualSPHysics 5   -->
<!-- defines beside <dampingzone>: a <dampingbox> open only to the right (+x) and a        -->
<!-- <dampingcylinder> around an axis along y through the water. redumax is so large that  -->
<!-- wherever the damping is full, one step stops the fluid.                               -->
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
                <pointmax x="2.1" y="0" z="0.8" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0" /><size x="1.9" y="2" z="0.5" /></drawbox>
                    <setmkbound mk="0" />
                    <drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="-1" z="0" /><size x="2" y="2" z="0.7" /></drawbox>
                </mainlist>
            </commands>
        </geometry>
        <initials>
            <velocity mkfluid="0" x="0.5" y="0" z="0" />
        </initials>
    </casedef>
    <execution>
        <special>
            <damping>
                <dampingbox>
                    <directions value="all,-left,-front,-back,-bottom,-top" comment="only +x" />
                    <limitmin>
                        <pointini x="-1" y="-1" z="-1" />
                        <pointend x="1.4" y="1" z="1" />
                    </limitmin>
                    <limitmax>
                        <pointini x="-1" y="-1" z="-1" />
                        <pointend x="1.6" y="1" z="1" />
                    </limitmax>
                    <overlimit value="1" />
                    <redumax value="1e6" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingbox>
                <dampingcylinder>
                    <point1 x="0.6" y="0" z="0.25" />
                    <point2 x="0.6" y="1" z="0.25" />
                    <limitmin radius="0.12" />
                    <limitmax radius="0.14" />
                    <overlimit value="0.04" />
                    <redumax value="1e6" />
                </dampingcylinder>
            </damping>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.01" />
        </parameters>
    </execution>
</case>
