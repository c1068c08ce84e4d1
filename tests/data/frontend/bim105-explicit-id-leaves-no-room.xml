<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM105: the explicit id 4294967294 is the last id a plan may use
     (status frames count 2^32 - 1 ids), so S is 2^32 - 1 and the one
     target block (1 vehicle x 1 target x 1 goal) needs id 2^32 - 1, which
     does not fit. A check that keeps S in 32 bits wraps or saturates it
     and lets the target collide with "Leg 1". -->
<plan name="Survey" format="1" id-bits="32">
  <fleet>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <targets max-per-vehicle="1">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Leg 1" id="4294967294"><operation><surface/></operation></goal>
  </goal>
</plan>
