"""An OpenFOAM interFoam case (Debian's openfoam 1912) of water and air in a 2D tank open at the
top: written (mesh, schemes, solvers, phases, initial fields), run on one core, and its water
fraction read back. The dam break (dam_break_openfoam) and the standing wave
(standing_wave_openfoam) are two such cases."""
import os
import re
import shutil
import subprocess
import time

import numpy as np

GRAVITY = 9.80665  # m/s^2, solidus-sph's default

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
"""


def write(case, path, cls, body):
    loc, obj = os.path.split(path)
    full = os.path.join(case, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w") as f:
        f.write(HEADER.format(cls=cls, loc=loc, obj=obj) + body)


def write_case(case, length, height, dx, walls, max_courant, end_time, write_interval, sigma=0.07,
               max_dt=1.0, alpha="uniform 0"):
    """An interFoam case of a 2D tank length x height [m], open at the top, in square cells of
    dx [m]: mesh, schemes, solvers, water and air (surface tension sigma [N/m]), gravity, the
    fields at rest, the water fraction given by `alpha` (an OpenFOAM internalField: "uniform 0",
    or a nonuniform List<scalar> in blockMesh's cell order, x fastest). Returns the cells along x
    and y."""
    shutil.rmtree(case, ignore_errors=True)
    nx, ny = round(length / dx), round(height / dx)
    write(case, "system/blockMeshDict", "dictionary", f"""
convertToMeters 1;
vertices ( (0 0 0) ({length} 0 0) ({length} {height} 0) (0 {height} 0)
           (0 0 {dx}) ({length} 0 {dx}) ({length} {height} {dx}) (0 {height} {dx}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1) );
boundary
(
    walls {{ type wall; faces ( (0 4 7 3) (2 6 5 1) (1 5 4 0) ); }}
    atmosphere {{ type patch; faces ( (3 7 6 2) ); }}
    frontAndBack {{ type empty; faces ( (0 3 2 1) (4 5 6 7) ); }}
);
""")
    write(case, "system/controlDict", "dictionary", f"""
application     interFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end_time};
deltaT          1e-5;
writeControl    adjustableRunTime;
writeInterval   {write_interval};
purgeWrite      0;
writeFormat     ascii;
writePrecision  8;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable no;
adjustTimeStep  yes;
maxCo           {max_courant};
maxAlphaCo      {max_courant};
maxDeltaT       {max_dt};
""")
    write(case, "system/fvSchemes", "dictionary", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U)  Gauss linearUpwind grad(U);
    div(phi,alpha) Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(case, "system/fvSolution", "dictionary", """
solvers
{
    "alpha.water.*"
    {
        nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1;
        MULESCorr yes; nLimiterIter 3;
        solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0;
    }
    "pcorr.*" { solver PCG; preconditioner DIC; tolerance 1e-5; relTol 0; }
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-7; relTol 0.05; }
    p_rghFinal { $p_rgh; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-7; relTol 0; }
}
PIMPLE { momentumPredictor no; nOuterCorrectors 1; nCorrectors 3; nNonOrthogonalCorrectors 0; }
relaxationFactors { equations { ".*" 1; } }
""")
    write(case, "constant/transportProperties", "dictionary", f"""
phases (water air);
water {{ transportModel Newtonian; nu 1e-06; rho 1000; }}
air {{ transportModel Newtonian; nu 1.48e-05; rho 1; }}
sigma {sigma};
""")
    write(case, "constant/turbulenceProperties", "dictionary", "simulationType laminar;\n")
    write(case, "constant/g", "uniformDimensionedVectorField",
          f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 {-GRAVITY} 0);\n")
    wall_u = "type noSlip;" if walls == "noSlip" else "type slip;"
    write(case, "0/U", "volVectorField", f"""
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    walls {{ {wall_u} }}
    atmosphere {{ type pressureInletOutletVelocity; value uniform (0 0 0); }}
    frontAndBack {{ type empty; }}
}}
""")
    write(case, "0/p_rgh", "volScalarField", """
dimensions [1 -1 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    walls { type fixedFluxPressure; value uniform 0; }
    atmosphere { type totalPressure; p0 uniform 0; }
    frontAndBack { type empty; }
}
""")
    write(case, "0/alpha.water", "volScalarField", f"""
dimensions [0 0 0 0 0 0 0];
internalField {alpha};
boundaryField
{{
    walls {{ type zeroGradient; }}
    atmosphere {{ type inletOutlet; inletValue uniform 0; value uniform 0; }}
    frontAndBack {{ type empty; }}
}}
""")
    return nx, ny


def run(case):
    """blockMesh, setFields (where the case has a setFieldsDict), interFoam on one core; returns
    interFoam's wall time [s]."""
    # Debian's OpenFOAM finds its etc/controlDict through WM_PROJECT_DIR, which its etc/bashrc
    # would set; the binaries need nothing else from that script.
    env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))

    def call(tool):
        log_path = os.path.join(case, f"log.{tool}")
        with open(log_path, "w") as log:
            if subprocess.run([tool], cwd=case, stdout=log, stderr=subprocess.STDOUT, env=env).returncode != 0:
                raise SystemExit(f"{tool} failed in {case}: see {log_path}")
    call("blockMesh")
    if os.path.exists(os.path.join(case, "system", "setFieldsDict")):
        call("setFields")
    start = time.monotonic()
    call("interFoam")
    return time.monotonic() - start


def read_alpha(path, nx, ny):
    """The water fraction of every cell as an (ny, nx) array: blockMesh numbers the cells of one
    block x fastest, then y."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if m is None:  # a uniform field (the first write, before the column has moved, cannot be)
        m = re.search(r"internalField\s+uniform\s+(\S+);", text)
        return np.full((ny, nx), float(m.group(1)))
    values = np.array(m.group(2).split(), dtype=float)
    if values.size != nx * ny:
        raise SystemExit(f"{path}: expected {nx * ny} cell values, found {values.size}")
    return values.reshape(ny, nx)


def write_times(case):
    """The case's time folders after t = 0, in order (OpenFOAM names them by their time)."""
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and float(d) > 0), key=float)
