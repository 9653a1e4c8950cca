<?xml version="1.0" encoding="UTF-8" ?>
<!-- A short 2-D flume with a flap wavemaker written as DualSPHysics' wave examples write   -->
<!-- it (execution/special/wavepaddles/flap): the paddle turns about a hinge 0.02 m below   -->
<!-- the bed (variabledraft -0.02) on its wet face. The same paddle as an irregular-wave    -->
<!-- flap (flap_spectrum) is switched off; the tests switch the two.                        -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01">
                <pointmin x="-0.05" y="0" z="-0.05" />
                <pointmax x="1.05" y="0" z="0.3" />
            </definition>
            <commands>
                <mainlist>
                    <setmkbound mk="0" />
                    <drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="-1" z="0" /><size x="1" y="2" z="0.25" /></drawbox>
                    <setmkbound mk="10" />
                    <drawbox><boxfill>solid</boxfill><point x="0.05" y="-1" z="0.01" /><size x="0.03" y="2" z="0.24" /></drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="0.5" y="0" z="0.05"><modefill>void</modefill><point x="0.08" y="-1" z="0" /><size x="0.92" y="2" z="0.15" /></fillbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10"><begin mov="1" start="0" /><mvnull id="1" /></objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>
                <flap>
                    <mkbound value="10" />
                    <start value="0.05" />
                    <duration value="0" />
                    <depth value="0.15" />
                    <variabledraft value="-0.02" />
                    <flapaxis0 x="0.085" y="0" z="-0.02" />
                    <flapaxis1 x="0.085" y="1" z="-0.02" />
                    <waveheight value="0.03" />
                    <waveperiod value="0.8" />
                    <gainstroke value="1" />
                    <phase value="0.5" />
                    <ramp value="0.2" />
                    <savemotion xpos="0.1" zpos="-0.1" />
                </flap>
                <flap_spectrum active="false">
                    <mkbound value="10" />
                    <depth value="0.15" />
                    <variabledraft value="-0.02" />
                    <start value="0.05" />
                    <flapaxis0 x="0.085" y="0" z="-0.02" />
                    <flapaxis1 x="0.085" y="1" z="-0.02" />
                    <spectrum value="jonswap" />
                    <discretization value="regular" />
                    <waveheight value="0.03" />
                    <waveperiod value="0.9" />
                    <peakcoef value="3.3" />
                    <waves value="20" />
                    <randomseed value="5" />
                    <serieini value="1.5" autofit="true" />
                    <ramptime value="0.2" />
                    <saveserie timemin="0" timemax="30" timedt="0.05" xpos="0" />
                    <savemotion xpos="0.1" zpos="-0.1" />
                </flap_spectrum>
            </wavepaddles>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="3" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.1" />
        </parameters>
    </execution>
</case>
