<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: every value below is written in a lexical form XML Schema
     allows and a hand-rolled parser might refuse: integers with a sign,
     leading zeros or surrounding blanks, booleans as 1/0, doubles with an
     exponent, a leading '+' or a trailing '.', capability lists split by
     tabs and line breaks. -->
<plan name="Lexical forms" format="1" id-bits=" +016 ">
  <fleet>
    <vehicle name="REMUS" id=" 0001 " speed="2E0"
             capabilities="	sidescan
                           camera  hover "/>
  </fleet>
  <goal name="Mission" priority=" +7 " execution-lock="1" completion-lock="0">
    <goal name="Leg 1" id="012">
      <operation>
        <lawnmower legs=" 2 " leg-length="2.0E+2" spacing="+25." heading="-0">
          <origin x=".5" y="-1e-1" z="3"/>
        </lawnmower>
      </operation>
    </goal>
    <goal name="Leg 2"><operation><surface/></operation></goal>
  </goal>
</plan>
