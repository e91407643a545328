<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's field (Section IV), map frame = these coordinates (metres, x east, y north).
     A is the entry corner of the square A-B-C-D; O is where the approach from the south starts,
     E the far end of the exit road north of C. The square is 76 m a side (the paper's route
     lengths, 206 m and 210 m, do not fit a 100 m square); D sits 4 m south of the square's corner so
     that Route #2 (via D) is about 4 m longer than Route #1 (via B). All junctions are
     non-signalised priority junctions.
     PoC origin: on O2A 15 m before its end (the stop line at A), heading north; destination:
     on C2E 4 m before its end. Route #1 O2A A2B B2C C2E (straight at A, left at B, right at C)
     is 206.3 m; Route #2 O2A A2D D2C C2E (left at A, right at D, straight at C) is 210.1 m,
     internal junction lanes included. -->
<nodes>
    <node id="O" x="0" y="-40" type="priority"/>
    <node id="A" x="0" y="0" type="priority"/>
    <node id="B" x="0" y="76" type="priority"/>
    <node id="C" x="-76" y="76" type="priority"/>
    <node id="D" x="-76" y="-4" type="priority"/>
    <node id="E" x="-76" y="116" type="priority"/>
</nodes>
