<?xml version="1.0"?>
<discriminant version="2" layout="ibug68" pairs="4" shrinkage="0.25">
  <landmark index="0" x="-1" y="0.5" weight="0.5"/>
  <landmark index="1" x="1" y="0.5"/>
  <label name="joy" pairs="2" offset="-0.7">
    <coefficients>0.1 -0.2</coefficients>
    <mean worst_unexplained="0.3">0.01 0.02</mean>
  </label>
  <label name="sadness" pairs="2" offset="-0.7">
    <coefficients>-0.1 0.2</coefficients>
    <mean worst_unexplained="0.4">-0.01 -0.02</mean>
  </label>
</discriminant>
