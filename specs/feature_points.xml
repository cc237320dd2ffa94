<?xml version="1.0" encoding="UTF-8"?>
<!-- The 84 MPEG-4 facial feature points.
  Sources (facts, not text): the project's MPEG-4 reference notes, section 5: ids and group
  sizes from visage FDP.cpp; sides from the standard's feature-point figures (copies in the
  Xface editor) checked against the Candide-3 model geometry (+x = subject's left); the FAPs
  that move each point from the FAP table (faps.xml). Corrected sides: 2.6, 2.8, 8.5 and 8.7 are on
  the subject's left (the Candide-3 report's wording swaps them with 2.7, 2.9, 8.6 and 8.8);
  8.10 is on the left and 8.9 on the right, whatever the parity of the index; 10.7 is the
  left lobe contact point and 10.8 the right one (Candide-3 swaps them).
  Descriptions are written for this project. mirror is the left/right twin, empty on the
  midline.
-->
<feature_points version="1">
  <point id="2.1" side="C" faps="3 14 15" mirror="">
    <description>Lowest point of the chin, on the midline</description>
  </point>
  <point id="2.2" side="C" faps="4 17" mirror="">
    <description>Middle of the upper lip's inner contour</description>
  </point>
  <point id="2.3" side="C" faps="5 16" mirror="">
    <description>Middle of the lower lip's inner contour</description>
  </point>
  <point id="2.4" side="L" faps="6 12" mirror="2.5">
    <description>Left corner of the inner lip contour</description>
  </point>
  <point id="2.5" side="R" faps="7 13" mirror="2.4">
    <description>Right corner of the inner lip contour</description>
  </point>
  <point id="2.6" side="L" faps="8" mirror="2.7">
    <description>Upper inner lip contour, halfway between 2.2 and the left corner 2.4</description>
  </point>
  <point id="2.7" side="R" faps="9" mirror="2.6">
    <description>Upper inner lip contour, halfway between 2.2 and the right corner 2.5</description>
  </point>
  <point id="2.8" side="L" faps="10" mirror="2.9">
    <description>Lower inner lip contour, halfway between 2.3 and the left corner 2.4</description>
  </point>
  <point id="2.9" side="R" faps="11" mirror="2.8">
    <description>Lower inner lip contour, halfway between 2.3 and the right corner 2.5</description>
  </point>
  <point id="2.10" side="C" faps="18" mirror="">
    <description>Chin boss, the most prominent point of the chin</description>
  </point>
  <point id="2.11" side="L" faps="" mirror="2.12">
    <description>Left corner of the chin</description>
  </point>
  <point id="2.12" side="R" faps="" mirror="2.11">
    <description>Right corner of the chin</description>
  </point>
  <point id="2.13" side="L" faps="" mirror="2.14">
    <description>Left angle of the jaw bone</description>
  </point>
  <point id="2.14" side="R" faps="" mirror="2.13">
    <description>Right angle of the jaw bone</description>
  </point>
  <point id="3.1" side="L" faps="19" mirror="3.2">
    <description>Middle of the left upper eyelid, on its inner contour (the lid margin)</description>
  </point>
  <point id="3.2" side="R" faps="20" mirror="3.1">
    <description>Middle of the right upper eyelid, on its inner contour (the lid margin)</description>
  </point>
  <point id="3.3" side="L" faps="21" mirror="3.4">
    <description>Middle of the left lower eyelid, on its inner contour (the lid margin)</description>
  </point>
  <point id="3.4" side="R" faps="22" mirror="3.3">
    <description>Middle of the right lower eyelid, on its inner contour (the lid margin)</description>
  </point>
  <point id="3.5" side="L" faps="23 25 27 29" mirror="3.6">
    <description>Centre of the left pupil</description>
  </point>
  <point id="3.6" side="R" faps="24 26 28 30" mirror="3.5">
    <description>Centre of the right pupil</description>
  </point>
  <point id="3.7" side="L" faps="" mirror="3.12">
    <description>Outer corner of the left eye</description>
  </point>
  <point id="3.8" side="R" faps="" mirror="3.11">
    <description>Inner corner of the right eye</description>
  </point>
  <point id="3.9" side="L" faps="" mirror="3.10">
    <description>Middle of the left lower eyelid, on its outer contour</description>
  </point>
  <point id="3.10" side="R" faps="" mirror="3.9">
    <description>Middle of the right lower eyelid, on its outer contour</description>
  </point>
  <point id="3.11" side="L" faps="" mirror="3.8">
    <description>Inner corner of the left eye</description>
  </point>
  <point id="3.12" side="R" faps="" mirror="3.7">
    <description>Outer corner of the right eye</description>
  </point>
  <point id="3.13" side="L" faps="" mirror="3.14">
    <description>Middle of the left upper eyelid, on its outer contour</description>
  </point>
  <point id="3.14" side="R" faps="" mirror="3.13">
    <description>Middle of the right upper eyelid, on its outer contour</description>
  </point>
  <point id="4.1" side="L" faps="31 37" mirror="4.2">
    <description>Inner end of the left eyebrow</description>
  </point>
  <point id="4.2" side="R" faps="32 38" mirror="4.1">
    <description>Inner end of the right eyebrow</description>
  </point>
  <point id="4.3" side="L" faps="33" mirror="4.4">
    <description>Highest point of the left eyebrow</description>
  </point>
  <point id="4.4" side="R" faps="34" mirror="4.3">
    <description>Highest point of the right eyebrow</description>
  </point>
  <point id="4.5" side="L" faps="35" mirror="4.6">
    <description>Outer end of the left eyebrow</description>
  </point>
  <point id="4.6" side="R" faps="36" mirror="4.5">
    <description>Outer end of the right eyebrow</description>
  </point>
  <point id="5.1" side="L" faps="39" mirror="5.2">
    <description>Middle of the left cheek</description>
  </point>
  <point id="5.2" side="R" faps="40" mirror="5.1">
    <description>Middle of the right cheek</description>
  </point>
  <point id="5.3" side="L" faps="41" mirror="5.4">
    <description>Left cheekbone</description>
  </point>
  <point id="5.4" side="R" faps="42" mirror="5.3">
    <description>Right cheekbone</description>
  </point>
  <point id="6.1" side="C" faps="43 44 45" mirror="">
    <description>Tip of the tongue</description>
  </point>
  <point id="6.2" side="C" faps="46" mirror="">
    <description>Middle of the tongue body</description>
  </point>
  <point id="6.3" side="L" faps="47" mirror="6.4">
    <description>Left edge of the tongue</description>
  </point>
  <point id="6.4" side="R" faps="47" mirror="6.3">
    <description>Right edge of the tongue</description>
  </point>
  <point id="7.1" side="C" faps="48 49 50" mirror="">
    <description>Top of the spine, the pivot of head rotation</description>
  </point>
  <point id="8.1" side="C" faps="51" mirror="">
    <description>Middle of the upper lip's outer contour</description>
  </point>
  <point id="8.2" side="C" faps="52" mirror="">
    <description>Middle of the lower lip's outer contour</description>
  </point>
  <point id="8.3" side="L" faps="53 59" mirror="8.4">
    <description>Left corner of the outer lip contour</description>
  </point>
  <point id="8.4" side="R" faps="54 60" mirror="8.3">
    <description>Right corner of the outer lip contour</description>
  </point>
  <point id="8.5" side="L" faps="55" mirror="8.6">
    <description>Upper outer lip contour, halfway between 8.1 and the left corner 8.3</description>
  </point>
  <point id="8.6" side="R" faps="56" mirror="8.5">
    <description>Upper outer lip contour, halfway between 8.1 and the right corner 8.4</description>
  </point>
  <point id="8.7" side="L" faps="57" mirror="8.8">
    <description>Lower outer lip contour, halfway between 8.2 and the left corner 8.3</description>
  </point>
  <point id="8.8" side="R" faps="58" mirror="8.7">
    <description>Lower outer lip contour, halfway between 8.2 and the right corner 8.4</description>
  </point>
  <point id="8.9" side="R" faps="" mirror="8.10">
    <description>Right peak of the Cupid's bow (highest point of the right upper outer lip)</description>
  </point>
  <point id="8.10" side="L" faps="" mirror="8.9">
    <description>Left peak of the Cupid's bow (highest point of the left upper outer lip)</description>
  </point>
  <point id="9.1" side="L" faps="61" mirror="9.2">
    <description>Outer edge of the left nostril</description>
  </point>
  <point id="9.2" side="R" faps="62" mirror="9.1">
    <description>Outer edge of the right nostril</description>
  </point>
  <point id="9.3" side="C" faps="63 64" mirror="">
    <description>Tip of the nose</description>
  </point>
  <point id="9.4" side="R" faps="" mirror="9.5">
    <description>Right end of the bottom edge of the nose</description>
  </point>
  <point id="9.5" side="L" faps="" mirror="9.4">
    <description>Left end of the bottom edge of the nose</description>
  </point>
  <point id="9.6" side="R" faps="" mirror="9.7">
    <description>Right upper edge of the nasal bone</description>
  </point>
  <point id="9.7" side="L" faps="" mirror="9.6">
    <description>Left upper edge of the nasal bone</description>
  </point>
  <point id="9.8" side="C" faps="" mirror="">
    <description>Top edge of the upper teeth</description>
  </point>
  <point id="9.9" side="C" faps="" mirror="">
    <description>Bottom edge of the lower teeth</description>
  </point>
  <point id="9.10" side="C" faps="" mirror="">
    <description>Bottom edge of the upper teeth</description>
  </point>
  <point id="9.11" side="C" faps="" mirror="">
    <description>Top edge of the lower teeth</description>
  </point>
  <point id="9.12" side="C" faps="" mirror="">
    <description>Middle of the lower edge of the nasal bone (the nose bump)</description>
  </point>
  <point id="9.13" side="L" faps="" mirror="9.14">
    <description>Left lower edge of the nasal bone</description>
  </point>
  <point id="9.14" side="R" faps="" mirror="9.13">
    <description>Right lower edge of the nasal bone</description>
  </point>
  <point id="9.15" side="C" faps="" mirror="">
    <description>Middle of the bottom edge of the nose</description>
  </point>
  <point id="10.1" side="L" faps="65" mirror="10.2">
    <description>Top of the left ear</description>
  </point>
  <point id="10.2" side="R" faps="66" mirror="10.1">
    <description>Top of the right ear</description>
  </point>
  <point id="10.3" side="L" faps="67" mirror="10.4">
    <description>Back of the left ear</description>
  </point>
  <point id="10.4" side="R" faps="68" mirror="10.3">
    <description>Back of the right ear</description>
  </point>
  <point id="10.5" side="L" faps="" mirror="10.6">
    <description>Lowest point of the left ear lobe</description>
  </point>
  <point id="10.6" side="R" faps="" mirror="10.5">
    <description>Lowest point of the right ear lobe</description>
  </point>
  <point id="10.7" side="L" faps="" mirror="10.8">
    <description>Lower point where the left ear lobe meets the face</description>
  </point>
  <point id="10.8" side="R" faps="" mirror="10.7">
    <description>Lower point where the right ear lobe meets the face</description>
  </point>
  <point id="10.9" side="L" faps="" mirror="10.10">
    <description>Upper point where the left ear meets the face</description>
  </point>
  <point id="10.10" side="R" faps="" mirror="10.9">
    <description>Upper point where the right ear meets the face</description>
  </point>
  <point id="11.1" side="C" faps="" mirror="">
    <description>Hairline on the midline of the forehead</description>
  </point>
  <point id="11.2" side="R" faps="" mirror="11.3">
    <description>Hairline at the right side of the forehead</description>
  </point>
  <point id="11.3" side="L" faps="" mirror="11.2">
    <description>Hairline at the left side of the forehead</description>
  </point>
  <point id="11.4" side="C" faps="" mirror="">
    <description>Top of the skull</description>
  </point>
  <point id="11.5" side="C" faps="" mirror="">
    <description>Top of the hair above 11.4 (gives the hair thickness)</description>
  </point>
  <point id="11.6" side="C" faps="" mirror="">
    <description>Back of the skull</description>
  </point>
</feature_points>
