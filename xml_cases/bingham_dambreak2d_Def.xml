<?xml version="1.0" encoding="UTF-8" ?>
<!-- Bingham dam break (2-D): a 0.25 x 0.25 m column of the paper's gel (yield stress 440 Pa,
     plastic viscosity 1.5 Pa s, density 1000 kg/m^3) collapses in a 1 m tank and stops once the
     stress falls below the yield stress (rho g h ~ tau_y at h ~ 4.5 cm). m = 1 s keeps the explicit
     viscous step (0.125 h^2 rho / (mu_pl + tau_y m)) affordable on a CPU; larger m needs the
     implicit viscosity of a later issue. Walls 0.015 m thick (3 layers at dp 0.005). -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="1:Rhop0, 2:Water column, 3:Max. water height" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" comment="h = coefh sqrt(2 dp^2) in 2-D" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.005" units_comment="metres (m)">
                <pointmin x="-0.05" y="0" z="-0.05" />
                <pointmax x="1.05" y="0" z="0.45" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.25" y="0" z="0.25" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.015" y="0" z="-0.015" />
                        <size x="1.03" y="0" z="0.015" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.015" y="0" z="0" />
                        <size x="0.015" y="0" z="0.4" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.0" y="0" z="0" />
                        <size x="0.015" y="0" z="0.4" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="2" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
            <parameter key="Visco" value="0" comment="unused: the phase gives the viscosity" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="1.5" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="1000" />
                    <visco value="0.0015" comment="kinematic plastic viscosity, m^2/s (1.5 Pa s)" />
                    <tau_yield value="0.44" comment="yield stress / density, Pa m^3/kg (440 Pa)" />
                    <HBP_m value="1" comment="Papanastasiou exponent, s" />
                    <HBP_n value="1" />
                </phase>
            </nnphases>
        </special>
    </execution>
</case>
