<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM001: "Leg 2" is never closed. The </goal> meant for "Mission"
     closes it instead, so the parser only notices at </plan>, which is
     where the error is reported. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2"><operation><surface/></operation>
  </goal>
</plan>
