/*--------------------------------*- C++ -*----------------------------------*\
  blockSettling regression check functionObjectsLES: bad input
\*---------------------------------------------------------------------------*/
FoamFile { version 2.0; format ascii; class dictionary; object controlDict.bad.nut; }

// Must stop with a FatalIOError naming the entry nut
functions
{
    bad
    {
        type            PkSGS;
        libs            ("libblockFunctionObjects.so");
        nut nutMissing;
    }
}
