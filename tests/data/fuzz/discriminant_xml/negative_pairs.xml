<?xml ver="1.0"?>
<discriminant version="1" layout="ibug68" pairs="5" shrinkage="0.25">
  <landmark index="0" x="-0" y="0.5" weight="0.6"/>
  <landmark index="4" x="1" y="0.5"/>
  <label name="joy" pairs="-2" offset="-0.7">
    <coefficients>0.1 -0.2</coefficients>
    </label>
</discriminant>
