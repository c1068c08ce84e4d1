<?xml version="1.1"?>
<!-- XML 1.1 lets a plan carry ESC, BEL and C1 controls by character
     reference: none may reach the terminal raw, in any message. -->
<plan name="p" format="1">
  <goal name="root">
    <goal name="x&#x9B;31m"/>
    <goal name="x&#x9B;31m"/>
    <goal name="y&#x1B;]0;owned&#x07;" id="7&#x1B;[2J"/>
  </goal>
</plan>
