<?xml version="1.0" encoding="UTF-8"?>
<!-- The 16 face regions of the quadratic deformation model (Obaid, Mukundan, Billinghurst,
  Sagar, CGIV 2009), as fapkit assigns MPEG-4 feature points to them.

  Each feature point has at most one owner: the region whose map moves it when an FDT is
  applied. <shared> lists neighbours (owned by another region, or by none) that a fit may
  add for support where the owned points are too few for the 12 parameters; a fit from a
  FAP stream still takes only the points the stream observes. In each left/right pair the
  lower-numbered region is the subject's right side (x < 0): Table I of the paper gives a
  smile only that way round (see the project's qdm-method notes).

  Origin: the assignment proposed in the project's qdm-method notes ("A region assignment
  that passes that check"). What changed and why:
  1. Owned sets: unchanged. They pass the smile check of Table I, and with owned,
     observable points a FAP -> FDT -> FAP round trip is exact in every region.
  2. Nose sides checked, as the notes ask, against the sides of specs/feature_points.xml
     (the standard's figure): 9.4 and 9.14 are on the subject's right, 9.5 and 9.13 on the
     left, so region 8 keeps 9.2 9.4 9.14 and region 9 keeps 9.1 9.5 9.13.
  3. Shared sets: new (the proposal has none). The reason for each is given at its region.
     The pupils 3.5 and 3.6 stay unowned (they anchor the normalisation) but are shared into
     the eye regions: normalised by its own pupils, a face's pupils never move, so they are
     fixed points known in every stream.
  4. Muscles: named for each region from facial anatomy (the paper derives its regions from
     the muscles but does not list them).
  Left unowned in 2D, as proposed: pupils 3.5 3.6, tongue 6.x, top of spine 7.1, teeth
  9.8-9.11, ears 10.x, skull 11.4-11.6.
-->
<regions version="1">
  <region number="1" name="right brow and forehead">
    <muscle>frontalis (lateral part)</muscle>
    <muscle>corrugator supercilii</muscle>
    <muscle>orbicularis oculi (orbital part, upper)</muscle>
    <owned>4.2 4.4 4.6 11.2</owned>
    <!-- 4.1: the corrugators and procerus pull both inner brow ends together; 11.1: the
         frontalis sheet spans the forehead up to the middle of the hairline -->
    <shared>4.1 11.1</shared>
  </region>
  <region number="2" name="left brow and forehead">
    <muscle>frontalis (lateral part)</muscle>
    <muscle>corrugator supercilii</muscle>
    <muscle>orbicularis oculi (orbital part, upper)</muscle>
    <owned>4.1 4.3 4.5 11.3</owned>
    <!-- mirror of region 1 -->
    <shared>4.2 11.1</shared>
  </region>
  <region number="3" name="glabella and nasal midline">
    <muscle>procerus</muscle>
    <muscle>frontalis (medial part)</muscle>
    <muscle>nasalis (transverse part)</muscle>
    <muscle>depressor septi nasi</muscle>
    <owned>11.1 9.6 9.7 9.12 9.3 9.15</owned>
    <!-- 4.1 4.2: procerus draws the inner brow ends down; 9.1 9.2: nasalis moves the
         nostril borders with the tip -->
    <shared>4.1 4.2 9.1 9.2</shared>
  </region>
  <region number="4" name="right upper eyelid and eye">
    <muscle>levator palpebrae superioris</muscle>
    <muscle>orbicularis oculi (palpebral part, upper)</muscle>
    <owned>3.2 3.14 3.8 3.12</owned>
    <!-- 3.6: the pupil, fixed after normalisation; 3.4: the lids meet when the eye closes -->
    <shared>3.6 3.4</shared>
  </region>
  <region number="5" name="left upper eyelid and eye">
    <muscle>levator palpebrae superioris</muscle>
    <muscle>orbicularis oculi (palpebral part, upper)</muscle>
    <owned>3.1 3.13 3.7 3.11</owned>
    <!-- mirror of region 4 -->
    <shared>3.5 3.3</shared>
  </region>
  <region number="6" name="right lower eyelid">
    <muscle>orbicularis oculi (palpebral part, lower)</muscle>
    <owned>3.4 3.10</owned>
    <!-- 3.6: the pupil, fixed after normalisation; 3.8 3.12: the eye corners, which bound
         the lower lid as well as the upper; 3.2: the lids meet when the eye closes -->
    <shared>3.6 3.8 3.12 3.2</shared>
  </region>
  <region number="7" name="left lower eyelid">
    <muscle>orbicularis oculi (palpebral part, lower)</muscle>
    <owned>3.3 3.9</owned>
    <!-- mirror of region 6 -->
    <shared>3.5 3.11 3.7 3.1</shared>
  </region>
  <region number="8" name="right side of the nose">
    <muscle>levator labii superioris alaeque nasi</muscle>
    <muscle>nasalis (alar part)</muscle>
    <owned>9.2 9.4 9.14</owned>
    <!-- 9.3 9.15: the tip and the base of the columella move with the alae -->
    <shared>9.3 9.15</shared>
  </region>
  <region number="9" name="left side of the nose">
    <muscle>levator labii superioris alaeque nasi</muscle>
    <muscle>nasalis (alar part)</muscle>
    <owned>9.1 9.5 9.13</owned>
    <!-- mirror of region 8 -->
    <shared>9.3 9.15</shared>
  </region>
  <region number="10" name="right cheek">
    <muscle>zygomaticus major</muscle>
    <muscle>zygomaticus minor</muscle>
    <muscle>orbicularis oculi (orbital part, lower)</muscle>
    <muscle>buccinator</muscle>
    <owned>5.2 5.4 2.14</owned>
    <!-- 8.4: zygomaticus major inserts at the mouth corner; 3.4: the rising cheek pushes
         the lower lid up (the smile's crow's feet) -->
    <shared>8.4 3.4</shared>
  </region>
  <region number="11" name="left cheek">
    <muscle>zygomaticus major</muscle>
    <muscle>zygomaticus minor</muscle>
    <muscle>orbicularis oculi (orbital part, lower)</muscle>
    <muscle>buccinator</muscle>
    <owned>5.1 5.3 2.13</owned>
    <!-- mirror of region 10 -->
    <shared>8.3 3.3</shared>
  </region>
  <region number="12" name="upper lip">
    <muscle>orbicularis oris (upper part)</muscle>
    <muscle>levator labii superioris</muscle>
    <owned>8.1 8.5 8.6 8.9 8.10 2.2 2.6 2.7</owned>
    <!-- 8.3 8.4 2.4 2.5: the corners close both lip contours; 9.15: the upper lip hangs
         from the base of the nose -->
    <shared>8.3 8.4 2.4 2.5 9.15</shared>
  </region>
  <region number="13" name="lower lip">
    <muscle>orbicularis oris (lower part)</muscle>
    <muscle>depressor labii inferioris</muscle>
    <owned>8.2 8.7 8.8 2.3 2.8 2.9</owned>
    <!-- 8.3 8.4 2.4 2.5: the corners close both lip contours; 2.10: mentalis pushes the
         lower lip up from the chin boss -->
    <shared>8.3 8.4 2.4 2.5 2.10</shared>
  </region>
  <region number="14" name="right mouth corner">
    <muscle>risorius</muscle>
    <muscle>levator anguli oris</muscle>
    <muscle>depressor anguli oris</muscle>
    <muscle>zygomaticus major (insertion at the modiolus)</muscle>
    <owned>2.5 8.4</owned>
    <!-- 8.6 8.8 2.7 2.9: the next points along both lip contours; 5.2: the cheek the
         corner is drawn into -->
    <shared>8.6 8.8 2.7 2.9 5.2</shared>
  </region>
  <region number="15" name="left mouth corner">
    <muscle>risorius</muscle>
    <muscle>levator anguli oris</muscle>
    <muscle>depressor anguli oris</muscle>
    <muscle>zygomaticus major (insertion at the modiolus)</muscle>
    <owned>2.4 8.3</owned>
    <!-- mirror of region 14 -->
    <shared>8.5 8.7 2.6 2.8 5.1</shared>
  </region>
  <region number="16" name="chin and jaw">
    <muscle>mentalis</muscle>
    <muscle>depressor labii inferioris (origin)</muscle>
    <muscle>platysma</muscle>
    <muscle>masseter and the jaw openers (digastric)</muscle>
    <owned>2.1 2.10 2.11 2.12</owned>
    <!-- 8.2 2.3: the lower lip rides on the jaw when it opens -->
    <shared>8.2 2.3</shared>
  </region>
</regions>
