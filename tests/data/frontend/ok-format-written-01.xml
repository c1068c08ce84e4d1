<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: format is an xs:integer, so " 01 " is the integer 1, format 1
     (a check that compares the text with "1" gets this wrong). -->
<plan name="Survey" format=" 01 ">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
