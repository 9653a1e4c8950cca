<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2-D: a concrete boulder (relativeweight 2.015, the founding study's concrete) resting on  -->
<!-- the bed of a tank of still water, its contacts written as DualSPHysics 5.4 writes them    -->
<!-- for Chrono (_FmtXML_Chrono.xml): a property with its friction and restitution, the bed's  -->
<!-- property in <links>, <chrono> with savedata, schemescale, <collision> (distancedp,        -->
<!-- contactmethod NSC), a bodyfloating and a bodyfixed with modelfile="AutoActual", Kfric and -->
<!-- Sfric on the body overriding the property, and RigidAlgorithm 3. The water must not move  -->
<!-- it: its weight less its buoyancy is carried by the bed (tests/post/test_dsph_style_cases_run.cpp). -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.1" y="0" z="0.3" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.2" />
                    </drawbox>
                    <!-- the boulder: 5 x 5 particles; its real surface, dp/2 beyond them, meets the bed's -->
                    <setmkbound mk="51" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.48" y="-1" z="0.01" />
                        <size x="0.04" y="2" z="0.04" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="0.2" y="0" z="0.05">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.1" />
                    </fillbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <properties>
            <property name="concrete">
                <Young_Modulus value="30000000000.0" comment="Young Modulus (N/m2)" />
                <PoissonRatio value="0.20" comment="Poisson Ratio (-)" />
                <Restitution_Coefficient value="0.20" comment="Restitution Coefficient (-)" />
                <Kfric value="0.60" comment="Kinetic friction coefficient" />
            </property>
            <links>
                <link mkbound="0" property="concrete" comment="Property for the fixed bound" />
            </links>
        </properties>
        <floatings>
            <floating mkbound="51" relativeweight="2.015" property="concrete" comment="The boulder" />
        </floatings>
    </casedef>
    <execution>
        <special>
            <chrono>
                <savedata value="0.01" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfloating id="boulder" mkbound="51" modelfile="AutoActual" Kfric="0.55" Sfric="0.65" />
                <bodyfixed id="flume" mkbound="0" modelfile="AutoActual" />
            </chrono>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="TimeMax" value="0.2" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
        </parameters>
    </execution>
</case>
