<?xml version="1.0" encoding="UTF-8"?>
<!-- fapkit's default neutral face: the 84 MPEG-4 feature points of an average adult head, in
  millimetres, designed by the project (the layout is ours; only the proportions are taken
  from the literature).

  Frame (MPEG-4): +x the subject's left, +y up, +z forward (out of the face). Origin: the
  midpoint between the pupils, on the plane of the corneas (z = 0). The face is exactly
  symmetric: every left point is its right twin with x negated. The mouth is closed, so the
  inner-lip pairs coincide: 2.2 = 2.3, 2.6 = 2.8, 2.7 = 2.9.

  Proportions: adult means, rounded, between the male and female values where they differ.
  Sources: L. G. Farkas, Anthropometry of the Head and Face, 2nd ed., Raven Press, 1994;
  L. G. Farkas, M. J. Katic, C. R. Forrest et al., "International anthropometric study of
  facial morphology in various ethnic groups/races", J. Craniofacial Surgery 16(4), 2005;
  N. A. Dodgson, "Variation and extrema of human interpupillary distance", Proc. SPIE 5291,
  2004.
    interpupillary distance    ~63 mm   (Dodgson: adult mean about 63)      3.5 - 3.6 = 63
    intercanthal width en-en   ~32 mm                                       3.11 - 3.8 = 32
    biocular width ex-ex       ~90 mm                                       3.7 - 3.12 = 90
    eye fissure height         ~10-11 mm                                    3.1 - 3.3 = 10.5
    nose height n-sn           ~50-55 mm (nasion 10 mm above the pupils)    53
    nose width al-al           ~31-35 mm                                    9.1 - 9.2 = 34
    nasal tip protrusion sn-prn ~18-20 mm                                   9.3.z - 9.15.z = 18
    upper lip height sn-sto    ~20-22 mm                                    9.15 - 2.2 = 21
    mouth width ch-ch          ~50-54 mm                                    8.3 - 8.4 = 50
    upper vermilion ls-sto     ~8-9 mm                                      8.1 - 2.2 = 8.5
    lower vermilion sto-li     ~9-10 mm                                     2.3 - 8.2 = 9.5
    lower face height sn-gn    ~64-72 mm                                    9.15 - 2.1 = 67
    mandible width go-go       ~91-97 mm                                    2.13 - 2.14 = 96
    forehead height tr-n       ~55-65 mm                                    11.1 - nasion = 60
    head height v-gn           ~220-230 mm                                  11.4 - 2.1 = 230
    head length g-op           ~185-195 mm                                  190 (glabella at z = +12)
    ear length sa-sba          ~60-63 mm                                    10.1 - 10.5 = 62
    head width at the ears     ~140-145 mm                                  10.1 - 10.2 = 144
  The standard's FAPU of this face: IRISD0 = 10.5, ES0 = 63, ENS0 = 43, MNS0 = 21, MW0 = 50.
  Depths (z) are plausible, not measured: the 2D deformation model does not use them.
-->
<face name="fapkit neutral">
  <!-- group 2 -->
  <point id="2.1" x="0" y="-110" z="6"/> <!-- Lowest point of the chin (gnathion) -->
  <point id="2.2" x="0" y="-64" z="9"/> <!-- Inner upper lip, middle: the stomion of a closed mouth -->
  <point id="2.3" x="0" y="-64" z="9"/> <!-- Inner lower lip, middle: coincides with 2.2 (mouth closed) -->
  <point id="2.4" x="22" y="-64" z="1"/> <!-- Inner lip corner, left -->
  <point id="2.5" x="-22" y="-64" z="1"/> <!-- Mirror of 2.4 -->
  <point id="2.6" x="11.5" y="-64" z="7"/> <!-- Inner upper lip between 2.2 and 2.4 -->
  <point id="2.7" x="-11.5" y="-64" z="7"/> <!-- Mirror of 2.6 -->
  <point id="2.8" x="11.5" y="-64" z="7"/> <!-- Inner lower lip between 2.3 and 2.4: coincides with 2.6 -->
  <point id="2.9" x="-11.5" y="-64" z="7"/> <!-- Mirror of 2.8 -->
  <point id="2.10" x="0" y="-97" z="12"/> <!-- Chin boss (pogonion) -->
  <point id="2.11" x="18" y="-104" z="2"/> <!-- Chin corner, left -->
  <point id="2.12" x="-18" y="-104" z="2"/> <!-- Mirror of 2.11 -->
  <point id="2.13" x="48" y="-86" z="-72"/> <!-- Jaw angle (gonion), left -->
  <point id="2.14" x="-48" y="-86" z="-72"/> <!-- Mirror of 2.13 -->
  <!-- group 3 -->
  <point id="3.1" x="31.5" y="5" z="1"/> <!-- Upper eyelid margin above the left pupil -->
  <point id="3.2" x="-31.5" y="5" z="1"/> <!-- Mirror of 3.1 -->
  <point id="3.3" x="31.5" y="-5.5" z="0"/> <!-- Lower eyelid margin below the left pupil -->
  <point id="3.4" x="-31.5" y="-5.5" z="0"/> <!-- Mirror of 3.3 -->
  <point id="3.5" x="31.5" y="0" z="0"/> <!-- Left pupil -->
  <point id="3.6" x="-31.5" y="0" z="0"/> <!-- Mirror of 3.5 -->
  <point id="3.7" x="45" y="1.5" z="-14"/> <!-- Outer corner of the left eye (exocanthion) -->
  <point id="3.8" x="-16" y="0" z="-6"/> <!-- Mirror of 3.11 -->
  <point id="3.9" x="31.5" y="-9" z="-1"/> <!-- Lower outer eyelid, left -->
  <point id="3.10" x="-31.5" y="-9" z="-1"/> <!-- Mirror of 3.9 -->
  <point id="3.11" x="16" y="0" z="-6"/> <!-- Inner corner of the left eye (endocanthion) -->
  <point id="3.12" x="-45" y="1.5" z="-14"/> <!-- Mirror of 3.7 -->
  <point id="3.13" x="31.5" y="9" z="0"/> <!-- Upper outer eyelid (lid crease), left -->
  <point id="3.14" x="-31.5" y="9" z="0"/> <!-- Mirror of 3.13 -->
  <!-- group 4 -->
  <point id="4.1" x="14" y="15" z="12"/> <!-- Inner end of the left eyebrow -->
  <point id="4.2" x="-14" y="15" z="12"/> <!-- Mirror of 4.1 -->
  <point id="4.3" x="35" y="22" z="6"/> <!-- Highest point of the left eyebrow -->
  <point id="4.4" x="-35" y="22" z="6"/> <!-- Mirror of 4.3 -->
  <point id="4.5" x="53" y="16" z="-12"/> <!-- Outer end of the left eyebrow -->
  <point id="4.6" x="-53" y="16" z="-12"/> <!-- Mirror of 4.5 -->
  <!-- group 5 -->
  <point id="5.1" x="40" y="-58" z="-6"/> <!-- Centre of the left cheek -->
  <point id="5.2" x="-40" y="-58" z="-6"/> <!-- Mirror of 5.1 -->
  <point id="5.3" x="42" y="-24" z="-4"/> <!-- Left cheek bone (malar eminence) -->
  <point id="5.4" x="-42" y="-24" z="-4"/> <!-- Mirror of 5.3 -->
  <!-- group 6 -->
  <point id="6.1" x="0" y="-66" z="2"/> <!-- Tongue tip, behind the teeth -->
  <point id="6.2" x="0" y="-66" z="-20"/> <!-- Tongue body -->
  <point id="6.3" x="18" y="-66" z="-15"/> <!-- Tongue border, left -->
  <point id="6.4" x="-18" y="-66" z="-15"/> <!-- Mirror of 6.3 -->
  <!-- group 7 -->
  <point id="7.1" x="0" y="-55" z="-90"/> <!-- Top of the spine: the head's centre of rotation -->
  <!-- group 8 -->
  <point id="8.1" x="0" y="-55.5" z="13"/> <!-- Outer upper lip, middle (labrale superius) -->
  <point id="8.2" x="0" y="-73.5" z="11"/> <!-- Outer lower lip, middle (labrale inferius) -->
  <point id="8.3" x="25" y="-64" z="2"/> <!-- Outer lip corner, left (cheilion) -->
  <point id="8.4" x="-25" y="-64" z="2"/> <!-- Mirror of 8.3 -->
  <point id="8.5" x="13" y="-57.5" z="11"/> <!-- Outer upper lip between 8.1 and 8.3 -->
  <point id="8.6" x="-13" y="-57.5" z="11"/> <!-- Mirror of 8.5 -->
  <point id="8.7" x="13" y="-71" z="9"/> <!-- Outer lower lip between 8.2 and 8.3 -->
  <point id="8.8" x="-13" y="-71" z="9"/> <!-- Mirror of 8.7 -->
  <point id="8.9" x="-5.5" y="-54.5" z="13"/> <!-- Mirror of 8.10 -->
  <point id="8.10" x="5.5" y="-54.5" z="13"/> <!-- Left peak of the Cupid's bow -->
  <!-- group 9 -->
  <point id="9.1" x="17" y="-37" z="2"/> <!-- Left nostril border (alare) -->
  <point id="9.2" x="-17" y="-37" z="2"/> <!-- Mirror of 9.1 -->
  <point id="9.3" x="0" y="-33" z="28"/> <!-- Nose tip (pronasale) -->
  <point id="9.4" x="-11" y="-42" z="7"/> <!-- Mirror of 9.5 -->
  <point id="9.5" x="11" y="-42" z="7"/> <!-- Bottom left edge of the nose -->
  <point id="9.6" x="-6" y="6" z="10"/> <!-- Mirror of 9.7 -->
  <point id="9.7" x="6" y="6" z="10"/> <!-- Upper left edge of the nose bone -->
  <point id="9.8" x="0" y="-57" z="6"/> <!-- Top of the upper teeth -->
  <point id="9.9" x="0" y="-74" z="4"/> <!-- Bottom of the lower teeth -->
  <point id="9.10" x="0" y="-65" z="6"/> <!-- Bottom of the upper teeth (incisal edge) -->
  <point id="9.11" x="0" y="-63" z="5"/> <!-- Top of the lower teeth (2 mm of overbite) -->
  <point id="9.12" x="0" y="-14" z="18"/> <!-- Middle lower edge of the nose bone (rhinion) -->
  <point id="9.13" x="8" y="-16" z="12"/> <!-- Lower left edge of the nose bone -->
  <point id="9.14" x="-8" y="-16" z="12"/> <!-- Mirror of 9.13 -->
  <point id="9.15" x="0" y="-43" z="10"/> <!-- Bottom middle of the nose (subnasale) -->
  <!-- group 10 -->
  <point id="10.1" x="72" y="10" z="-85"/> <!-- Top of the left ear (superaurale) -->
  <point id="10.2" x="-72" y="10" z="-85"/> <!-- Mirror of 10.1 -->
  <point id="10.3" x="76" y="-20" z="-100"/> <!-- Back of the left ear (postaurale) -->
  <point id="10.4" x="-76" y="-20" z="-100"/> <!-- Mirror of 10.3 -->
  <point id="10.5" x="70" y="-52" z="-82"/> <!-- Bottom of the left ear lobe (subaurale) -->
  <point id="10.6" x="-70" y="-52" z="-82"/> <!-- Mirror of 10.5 -->
  <point id="10.7" x="67" y="-45" z="-78"/> <!-- Lower contact of the left ear lobe with the face -->
  <point id="10.8" x="-67" y="-45" z="-78"/> <!-- Mirror of 10.7 -->
  <point id="10.9" x="67" y="3" z="-78"/> <!-- Upper contact of the left ear with the face -->
  <point id="10.10" x="-67" y="3" z="-78"/> <!-- Mirror of 10.9 -->
  <!-- group 11 -->
  <point id="11.1" x="0" y="70" z="6"/> <!-- Hairline, middle (trichion) -->
  <point id="11.2" x="-45" y="62" z="-20"/> <!-- Mirror of 11.3 -->
  <point id="11.3" x="45" y="62" z="-20"/> <!-- Hairline, left border -->
  <point id="11.4" x="0" y="120" z="-80"/> <!-- Top of the skull (vertex) -->
  <point id="11.5" x="0" y="128" z="-80"/> <!-- Hair over 11.4 (8 mm) -->
  <point id="11.6" x="0" y="40" z="-178"/> <!-- Back of the skull (opisthocranion) -->
</face>
