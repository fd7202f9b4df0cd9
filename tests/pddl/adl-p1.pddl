; Open both rooms: the hall's switches s1 and s2 are in the office, so ann
; walks there (or bob, who holds the remote, flips them from anywhere).
(define (problem lights-p1)
  (:domain lights)
  (:objects hall office store - room ann bob - agent s1 s2 s3 - switch r - remote)
  (:init (in ann hall) (in bob store) (holds bob r) (adjacent office hall) (adjacent store office)
         (wired s1 hall) (wired s2 hall) (wired s3 store) (located s1 office) (located s2 office)
         (located s3 store))
  (:goal (and (forall (?x - room) (imply (not (= ?x office)) (open ?x)))
              (or (in ann office) (in ann store)))))
