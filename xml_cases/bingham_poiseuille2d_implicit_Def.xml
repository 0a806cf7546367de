<?xml version="1.0" encoding="UTF-8" ?>
<!-- Bingham plane Poiseuille flow with the implicit viscous term (ViscoImplicit 1): the case of
     bingham_poiseuille2d_Def.xml at m = 100 s (regularisation error of the 1-D solution near 0.1 %).
     The explicit viscous step 0.125 h^2 rho / (mu_pl + tau_y m) = 2.5e-8 s would take 2.4e6 steps
     to TimeMax; implicit, the Courant limit (1.4e-4 s) decides: about 430 steps. Plates at z = 0
     and 1 cm, body force 10 m/s^2 along x, periodic in x; gel 1 Pa s, 25 Pa, plug of half the gap,
     analytic plug velocity 31.25 mm/s. -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="10" y="0" z="0" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="1:Rhop0, 2:Water column, 3:Max. water height" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="1.0" auto="false" comment="given: the body force gives no useful wave speed" />
            <coefh value="1.0" comment="h = coefh sqrt(2 dp^2) in 2-D" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.0005" units_comment="metres (m)">
                <pointmin x="-0.001" y="0" z="-0.002" />
                <pointmax x="0.01" y="0" z="0.012" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="-0.001" />
                        <size x="0.0075" y="0" z="0.001" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.01" />
                        <size x="0.0075" y="0" z="0.001" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.0005" />
                        <size x="0.0075" y="0" z="0.009" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic (leapfrog Verlet is unstable for viscosity-dominated flow)" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="1" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
            <parameter key="Visco" value="0" comment="unused: the phase gives the viscosity" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="0" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="0.06" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="XPeriodicIncY" value="0" comment="x is periodic" />
            <parameter key="XPeriodicIncZ" value="0" />
            <parameter key="ViscoImplicit" value="1" comment="backward-Euler viscous term: no viscous step limit" />
            <parameter key="ViscoImplicitTolerance" value="1e-6" comment="velocity error / velocity per solve" />
            <parameter key="ViscoImplicitMaxIter" value="1000" />
            <parameter key="ViscoImplicitPicard" value="0" comment="0: viscosity lagged from the start of each update" />
            <parameter key="ViscoImplicitPrecond" value="jacobi" />
        </parameters>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="1000" />
                    <visco value="0.001" comment="kinematic plastic viscosity, m^2/s (1 Pa s)" />
                    <tau_yield value="0.025" comment="yield stress / density, Pa m^3/kg (25 Pa)" />
                    <HBP_m value="100" comment="Papanastasiou exponent, s" />
                    <HBP_n value="1" comment="1: Bingham" />
                </phase>
            </nnphases>
        </special>
    </execution>
</case>
