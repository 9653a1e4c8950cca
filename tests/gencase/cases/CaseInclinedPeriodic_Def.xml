<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2-D inclined channel, periodic in x with XPeriodicIncZ: a bed of slope 1:10 falling   -->
<!-- towards +x, 0.1 m of water on it moving at 0.5 m/s along the bed, gravity normal to   -->
<!-- the bed (so the layer stays uniform). The period is 0.4 m (40 columns of dp 0.01); a  -->
<!-- particle leaving through x = 0.395 comes back through x = -0.005 raised by 0.04 m,    -->
<!-- where the bed is 0.04 m higher. The drawn faces lie 0.05 dp off the lattice rows, so  -->
<!-- the layout repeats exactly every 10 columns (moved 1 dp down).                        -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="-0.976131" y="0" z="-9.761308" comment="9.81 m/s^2 normal to the bed: (-0.1, -1)/sqrt(1.01)" />
            <rhop0 value="1000" />
            <rhopgradient value="1" comment="uniform rho0: a hydrostatic start along z would not fit the tilted layer" />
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
                <pointmin x="-0.05" y="0" z="-0.2" />
                <pointmax x="0.45" y="0" z="0.2" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <!-- the water: 0.1 m above the bed's top face z = -0.1 x + 0.0005 -->
                    <setmkfluid mk="0" />
                    <drawprism>
                        <point x="-0.004" y="-1" z="0.0009" />
                        <point x="-0.004" y="-1" z="0.1009" />
                        <point x="0.394" y="-1" z="0.0611" />
                        <point x="0.394" y="-1" z="-0.0389" />
                        <point x="-0.004" y="1" z="0.0009" />
                        <point x="-0.004" y="1" z="0.1009" />
                        <point x="0.394" y="1" z="0.0611" />
                        <point x="0.394" y="1" z="-0.0389" />
                    </drawprism>
                    <!-- the bed: 4 layers under its top face -->
                    <setmkbound mk="0" />
                    <drawprism>
                        <point x="-0.004" y="-1" z="-0.0391" />
                        <point x="-0.004" y="-1" z="0.0009" />
                        <point x="0.394" y="-1" z="-0.0389" />
                        <point x="0.394" y="-1" z="-0.0789" />
                        <point x="-0.004" y="1" z="-0.0391" />
                        <point x="-0.004" y="1" z="0.0009" />
                        <point x="0.394" y="1" z="-0.0389" />
                        <point x="0.394" y="1" z="-0.0789" />
                    </drawprism>
                </mainlist>
            </commands>
        </geometry>
        <initials>
            <velocity mkfluid="0" x="0.497519" y="0" z="-0.0497519" comment="0.5 m/s along the bed" />
        </initials>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="Kernel" value="2" comment="Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="Artificial" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" comment="Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Boundary" value="2" comment="mDBC" />
            <parameter key="SlipMode" value="1" />
            <parameter key="XPeriodicIncY" value="0" />
            <parameter key="XPeriodicIncZ" value="0.04" comment="the bed's fall over one period" />
            <parameter key="TimeMax" value="0.5" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 0.05" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
